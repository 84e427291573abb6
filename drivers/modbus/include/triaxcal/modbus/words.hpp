#pragma once
/// 32-bit values across two 16-bit registers: IEEE-754 single floats and 32-bit integers, in
/// either word order. Pure functions, shared by the client and by a server or emulator that
/// fills its register map the same way.
#include <array>
#include <bit>
#include <cstdint>

#include "triaxcal/modbus/options.hpp"

namespace triaxcal::modbus {

/// Two registers as they appear at ascending addresses.
using register_pair = std::array<std::uint16_t, 2>;

/// The registers holding `value`, in `order`.
constexpr register_pair to_registers(std::uint32_t value, word_order order) noexcept {
    const auto high = static_cast<std::uint16_t>(value >> 16);
    const auto low = static_cast<std::uint16_t>(value & 0xFFFFu);
    return order == word_order::big ? register_pair{high, low} : register_pair{low, high};
}

/// The 32-bit value held by `regs`, in `order`.
constexpr std::uint32_t uint32_from(register_pair regs, word_order order) noexcept {
    const std::uint32_t high = order == word_order::big ? regs[0] : regs[1];
    const std::uint32_t low = order == word_order::big ? regs[1] : regs[0];
    return (high << 16) | low;
}

constexpr register_pair to_registers(std::int32_t value, word_order order) noexcept {
    return to_registers(static_cast<std::uint32_t>(value), order);
}
constexpr std::int32_t int32_from(register_pair regs, word_order order) noexcept {
    return static_cast<std::int32_t>(uint32_from(regs, order));
}

constexpr register_pair to_registers(float value, word_order order) noexcept {
    return to_registers(std::bit_cast<std::uint32_t>(value), order);
}
constexpr float float_from(register_pair regs, word_order order) noexcept {
    return std::bit_cast<float>(uint32_from(regs, order));
}

}  // namespace triaxcal::modbus
