/// The options of `triaxcal campaign` (docs/campaigns.md, docs/cli.md).
#include "cli/command_specs.hpp"

namespace triaxcal::cli::specs {

const command_spec& campaign() {
    static const command_spec s = [] {
        command_spec c{"campaign",
                       "Qualification campaigns: run FILE (each DUT in turn, recorded in the lab "
                       "store, then a summary), resume ID, list, show ID.",
                       "ACTION [FILE|ID]",
                       "run FILE | resume ID | list | show ID",
                       "run FILE | resume ID | list | show ID",
                       1,
                       2,
                       {db_option()}};
        option_spec out;
        out.name = "out";
        out.kind = value_kind::output_dir;
        out.value_name = "DIR";
        out.help = "the campaign's directory (run; default campaigns/<id>-<UTC time>)";
        c.options.push_back(out);
        option_spec seed;
        seed.name = "seed";
        seed.kind = value_kind::count;
        seed.value_name = "N";
        seed.help = "seed of the first DUT's run, N+1 the second's, … (run; default 1)";
        c.options.push_back(seed);
        for (const auto& [name, help] : std::vector<std::pair<std::string, std::string>>{
                 {"yes", "answer every prompt (the swaps, the mountings) at once"},
                 {"realtime", "wait in wall-clock time"},
                 {"quiet", "no info lines"},
                 {"monte-carlo", "validate each point's uncertainty by Monte Carlo"}}) {
            option_spec f;
            f.name = name;
            f.kind = value_kind::flag;
            f.help = help;
            c.options.push_back(f);
        }
        option_spec format;
        format.name = "format";
        format.value_name = "table|json";
        format.help = "output format of list and show (default table)";
        format.choices = {"table", "json"};
        c.options.push_back(format);
        option_spec op;
        op.name = "operator";
        op.value_name = "NAME";
        op.help = "who records (default $TRIAXCAL_OPERATOR, else the login)";
        c.options.push_back(op);
        option_spec override_guard;
        override_guard.name = "override";
        override_guard.value_name = "REASON";
        override_guard.help =
            "run (or resume) although a reference instrument of the bench fails the traceability "
            "guard; the reason, who gave it and the assets are recorded with every DUT's run, "
            "calibration and certificates";
        c.options.push_back(override_guard);
        return c;
    }();
    return s;
}

namespace {

option_spec within_option() {
    option_spec o;
    o.name = "within";
    o.value_name = "Nd|Nw";
    o.help = "also the assets due within N days (d) or weeks (w) from now (default 0d: due now)";
    return o;
}

/// campaign's options but --format (schedules print what campaigns print).
std::vector<option_spec> run_options() {
    std::vector<option_spec> o;
    for (const auto& x : campaign().options)
        if (x.name != "format") o.push_back(x);
    o.push_back(within_option());
    return o;
}

}  // namespace

const command_spec& schedule() {
    static const command_spec s = [] {
        command_spec c{"schedule",
                       "Calibrate what is due: run FILE (a campaign file whose DUTs are a query) "
                       "runs, as a campaign, the assets it selects that are due (--within).",
                       "run FILE",
                       "run FILE",
                       "run FILE",
                       2,
                       2,
                       run_options()};
        return c;
    }();
    return s;
}

const command_spec& scheduler() {
    static const command_spec s = [] {
        command_spec c{"scheduler",
                       "Keep calibrating what falls due: schedule run FILE now and again every "
                       "--check-every, until SIGINT or SIGTERM.",
                       "FILE",
                       "a campaign file whose DUTs are a query",
                       "FILE",
                       1,
                       1,
                       run_options()};
        option_spec every;
        every.name = "check-every";
        every.value_name = "Nm|Nh|Nd";
        every.help = "how often to look for assets due (default 1h; 1m to 30d)";
        c.options.push_back(every);
        return c;
    }();
    return s;
}

}  // namespace triaxcal::cli::specs
