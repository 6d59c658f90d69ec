// `accelcal sim-server`: the simulated station on 127.0.0.1, for rehearsing plans and for
// testing any SCPI client against it.
#include <fmt/format.h>
#include <csignal>

#include <atomic>
#include <chrono>
#include <cmath>

#include "accelcal/simulator/scpi_server.hpp"
#include "accelcal/simulator/station_sim_file.hpp"
#include "accelcal/station/station_file.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) {
  g_stop = true;
}

struct SimArgs {
  std::string station;
  std::optional<int> port;
  std::optional<double> duration_s;
  simulator::FaultPlan dmm_faults;
  long stall_ms = 0;
};

int run_sim_server(SimArgs a) {
  if (a.duration_s && !(*a.duration_s > 0.0)) {
    throw Error("--duration-s must be a positive number of seconds (inf: until stopped), got " +
                format_number(*a.duration_s));
  }
  const station::StationFile s = station::read_station_file(a.station);
  const simulator::StationSimOptions options = simulator::parse_station_sim(s.text, s.file);
  const int port = a.port.value_or(s.simulator_port);
  if (port < 0 || port > 65534) throw Error("--port must lie in 0..65534");
  a.dmm_faults.stall = std::chrono::milliseconds(a.stall_ms);
  simulator::StationSim station(options);
  simulator::SimServer server(station, port, port == 0 ? 0 : port + 1, a.dmm_faults);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::cout << fmt::format(
                   "accelcal sim-server: DMM on 127.0.0.1:{}, head on 127.0.0.1:{} (time scale "
                   "{}); Ctrl-C stops",
                   server.dmm_port(), server.head_port(), options.time_scale)
            << std::endl;
  server.serve_until(g_stop, a.duration_s.value_or(HUGE_VAL));
  return 0;
}

}  // namespace

void add_sim_server_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<SimArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sim-server", "Serve the simulated station (DMM and dividing head) on 127.0.0.1");
  cmd->add_option("--station", args->station, "Station file with a [simulator] table")->required();
  cmd->add_option("--port", args->port,
                  "DMM port (the head listens on the next); default: the station file's, 0: any "
                  "free port");
  cmd->add_option("--duration-s", args->duration_s,
                  "Stop after this many seconds (default and inf: until Ctrl-C or SIGTERM)");
  cmd->add_option("--drop-at", args->dmm_faults.drop_at,
                  "Fault: close the DMM link instead of sending reply number N (once)");
  cmd->add_option("--stall-at", args->dmm_faults.stall_at,
                  "Fault: delay DMM reply number N by --stall-ms (once)");
  cmd->add_option("--stall-ms", args->stall_ms, "Delay for --stall-at, ms");
  cmd->add_option("--garbage-at", args->dmm_faults.garbage_at,
                  "Fault: send garbage instead of DMM reply number N (once)");
  cmd->footer(
      "Example:\n"
      "  accelcal sim-server --station examples/station/simulated-001.toml --port 5025\n"
      "  accelcal sim-server --station examples/station/simulated-001.toml --port 0 "
      "--drop-at 20 --duration-s 60");
  cmd->callback([args, &action] { action = [args] { return run_sim_server(*args); }; });
}

}  // namespace accelcal::cli
