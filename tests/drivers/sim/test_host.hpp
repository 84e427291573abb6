#pragma once
// A host_services for tests: a simulated bench clock that wait() advances, prompts answered at
// once and recorded, logs recorded.
#include <string>
#include <vector>

#include "triaxcal/instrument.hpp"

namespace triaxcal::sim::testing {

class test_host final : public host_services {
public:
    double now() const override { return now_; }
    void wait(double seconds) override {
        waits.push_back(seconds);
        if (seconds > 0) now_ += seconds;
    }
    void prompt(const std::string& text) override { prompts.push_back(text); }
    void log_info(const std::string& text) override { infos.push_back(text); }
    void log_warning(const std::string& text) override { warnings.push_back(text); }
    bool realtime() const override { return false; }

    std::vector<double> waits;
    std::vector<std::string> prompts;
    std::vector<std::string> infos;
    std::vector<std::string> warnings;

private:
    double now_ = 0;
};

}  // namespace triaxcal::sim::testing
