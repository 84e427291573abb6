#pragma once
/// operator-prompt: the positioner of a real bench. Shows the operator the instruction with the
/// mounting's label and its two vectors, and returns when the operator confirms.
#include <string>

#include "triaxcal/instrument.hpp"

namespace triaxcal::instruments {

class operator_prompt final : public positioner {
public:
    static constexpr const char* version = "1.0.0";
    /// Throws instrument_error without host services (there is no operator to ask).
    explicit operator_prompt(const instrument_context& c);
    std::string identity() const override;
    void open() override {}
    void close() noexcept override {}
    /// host->prompt(text) with text = prompt_text(nominal, instruction); throws
    /// triaxcal::aborted if the operator declines.
    void mount(const mounting& nominal, const std::string& instruction) override;
    /// The instruction (or "Mount the DUT") followed by the label, the motion and the up
    /// direction in the DUT frame.
    static std::string prompt_text(const mounting& nominal, const std::string& instruction);

private:
    std::string role_;
    host_services* host_;
};

}  // namespace triaxcal::instruments
