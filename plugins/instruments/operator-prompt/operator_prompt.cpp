#include "operator_prompt.hpp"

#include <cmath>
#include <sstream>

#include "triaxcal/error.hpp"

namespace triaxcal::instruments {

namespace {
std::string vector_text(const vec3& v) {
    std::ostringstream o;
    o.precision(4);
    o << "[";
    for (int i = 0; i < 3; ++i) o << (i ? ", " : "") << (std::abs(v[i]) < 5e-5 ? 0.0 : v[i]);
    o << "]";
    return o.str();
}
}  // namespace

operator_prompt::operator_prompt(const instrument_context& c)
    : role_(c.role.empty() ? "positioner" : c.role), host_(c.host) {
    if (!host_) throw instrument_error(role_, "operator-prompt needs host services (operator)");
}

std::string operator_prompt::identity() const {
    return std::string("triaxcal operator prompt operator-prompt ") + version +
           " (manual mounting, confirmed by the operator)";
}

std::string operator_prompt::prompt_text(const mounting& nominal, const std::string& instruction) {
    std::string text = instruction.empty() ? "Mount the DUT" : instruction;
    if (!nominal.label.empty()) text += "\n    mounting: " + nominal.label;
    text += "\n    DUT-frame direction of the table motion: " + vector_text(nominal.motion);
    text += "\n    DUT-frame direction pointing up: " + vector_text(nominal.up);
    return text;
}

void operator_prompt::mount(const mounting& nominal, const std::string& instruction) {
    host_->prompt(prompt_text(nominal, instruction));
}

}  // namespace triaxcal::instruments
