/// Protocol drivers: DUT stream ingest (framed samples parsed with their CRC, and CSV lines, from
/// an in-memory buffer fed in 4 KiB chunks as port reads deliver them), and Modbus TCP round
/// trips on loopback against the in-process libmodbus server. Items are frames (or lines) and
/// round trips, so items_per_second reads directly as frames/s and round trips/s.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <span>
#include <string>
#include <vector>

#include "triaxcal/modbus/client.hpp"
#include "triaxcal/modbus/server.hpp"
#include "triaxcal/serial/decoders.hpp"
#include "triaxcal/serial/frame.hpp"

namespace {

using namespace triaxcal;

constexpr int stream_frames = 100000;  // 100 s of a 1 kHz sensor
constexpr std::size_t chunk_bytes = 4096;

serial::stream_sample sample_number(int i) {
    return {1e-3 * i, {0.1 * i, -9.80665 + 1e-4 * i, 0.5 - 1e-5 * i}};
}

std::vector<std::uint8_t> framed_stream() {
    serial::frame_encoder enc;
    std::vector<std::uint8_t> out;
    for (int i = 0; i < stream_frames; ++i) enc.encode(sample_number(i), out);
    return out;
}

std::vector<std::uint8_t> csv_stream() {
    std::string text;
    for (int i = 0; i < stream_frames; ++i) text += serial::format_csv_line(sample_number(i));
    return {text.begin(), text.end()};
}

void ingest(benchmark::State& state, const std::vector<std::uint8_t>& stream,
            serial::stream_format format) {
    serial::options o;
    o.format = format;
    std::vector<serial::stream_sample> samples;
    samples.reserve(stream_frames);
    for (auto _ : state) {
        auto decoder = serial::make_decoder(o);
        samples.clear();
        for (std::size_t i = 0; i < stream.size(); i += chunk_bytes)
            decoder->feed(std::span(stream).subspan(i, std::min(chunk_bytes, stream.size() - i)),
                          samples);
        if (samples.size() != static_cast<std::size_t>(stream_frames))
            state.SkipWithError("samples lost");
        benchmark::DoNotOptimize(samples.data());
    }
    state.SetItemsProcessed(state.iterations() * stream_frames);
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(stream.size()));
}

void BM_serial_framed_ingest(benchmark::State& state) {
    static const auto stream = framed_stream();
    ingest(state, stream, serial::stream_format::framed);
}
BENCHMARK(BM_serial_framed_ingest)->Unit(benchmark::kMillisecond);

void BM_serial_csv_ingest(benchmark::State& state) {
    static const auto stream = csv_stream();
    ingest(state, stream, serial::stream_format::csv);
}
BENCHMARK(BM_serial_csv_ingest)->Unit(benchmark::kMillisecond);

/// One request and its reply per iteration: read `state.range(0)` holding registers.
void BM_modbus_read_round_trip(benchmark::State& state) {
    modbus::tcp_server server({0, 0, 125, 0});
    modbus::client client(server.uri());
    client.connect();
    const int count = static_cast<int>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(client.read_holding_registers(0, count));
    state.SetItemsProcessed(state.iterations());
}
// Real time: the server answers on its own thread, so the client's CPU time is not the cost.
BENCHMARK(BM_modbus_read_round_trip)
    ->Arg(2)
    ->Arg(125)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

void BM_modbus_write_float_round_trip(benchmark::State& state) {
    modbus::tcp_server server({0, 0, 16, 0});
    modbus::client client(server.uri());
    client.connect();
    float value = 0;
    for (auto _ : state) client.write_float(4, value += 0.5f);
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_modbus_write_float_round_trip)->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
