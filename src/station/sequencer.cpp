#include "accelcal/station/sequencer.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <thread>

#include "accelcal/instruments/instrument_error.hpp"
#include "accelcal/store/clock_check.hpp"
#include "timeline.hpp"

namespace accelcal::station {

namespace {

using Clock = std::chrono::steady_clock;

bool stopping(const SequencerHooks& h) {
  return h.stop != nullptr && h.stop->load();
}

// The time between two polls of an instrument, station seconds (poll_interval_s is the host's).
double poll_s(const StationFile& station) {
  return station.poll_interval_s * station.clock_scale;
}

// The deadline is the host's: it guards against a head that never answers READY, however
// its clock runs.
void settle(instruments::Positioner& head, const StationFile& station, double angle_deg,
            Timeline& time) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(station.settle_timeout_s);
  while (!head.settled()) {
    if (time.stopping()) return;
    if (Clock::now() > deadline) {
      throw instruments::InstrumentError(
          instruments::FaultKind::timeout, "positioner",
          fmt::format("the head did not report settled at {} deg within {} s (settle_timeout_s)",
                      angle_deg, station.settle_timeout_s));
    }
    time.wait_s(poll_s(station));
  }
}

// The difference between two head angles, deg, modulo a turn (in [-180, 180)): 360 deg and
// 0 deg are the same position of the head.
double angle_difference_deg(double a_deg, double b_deg) {
  const double d = std::fmod(a_deg - b_deg, 360.0);
  if (d >= 180.0) return d - 360.0;
  if (d < -180.0) return d + 360.0;
  return d;
}

// Moves the head to the step's angle, waits for it to settle, and checks that the head reports
// the planned angle: a move lost on the link (a dropped line, a head restarted) leaves the head
// elsewhere while it reports settled. A mismatch is re-commanded up to move_retries times (each
// an event); one that persists is a fault. Returns the verified angle the head reports, or
// nothing when a stop was requested while waiting.
std::optional<double> move_verified(instruments::Positioner& head, const StationFile& station,
                                    const calibration::Step& step, double settle_s,
                                    store::Store& db, long run_id, Timeline& time) {
  for (int attempt = 0;; ++attempt) {
    head.move_to(step.angle_deg);
    settle(head, station, step.angle_deg, time);
    time.wait_s(settle_s);
    if (time.stopping()) return std::nullopt;
    const double reported = head.position_deg();
    const double off = angle_difference_deg(reported, step.angle_deg);
    if (std::abs(off) <= station.position_tolerance_deg) return reported;
    const std::string what = fmt::format(
        "step {}: the head reports {} deg for the planned {} deg ({:+.6g} deg, tolerance {} deg)",
        step.index + 1, reported, step.angle_deg, off, station.position_tolerance_deg);
    if (attempt >= station.move_retries) {
      throw instruments::InstrumentError(
          instruments::FaultKind::instrument, "positioner",
          fmt::format("{}; still so after {} re-commanded move(s) (move_retries)", what, attempt));
    }
    db.add_event(run_id, "position", what + "; the move is commanded again");
  }
}

// The chamber as a viewer of the database shows it (the result "chamber", replaced at every
// reading of a soak; docs/serve.md): its reading against the set point and the time held.
std::string chamber_state_json(const SoakProgress& p, bool soaked) {
  nlohmann::ordered_json j;
  j["state"] = soaked ? "soaked" : "soaking";
  j["set_point_C"] = p.set_C;
  j["temperature_C"] = p.temperature_C;
  j["distance_C"] = p.distance_C;
  j["held_s"] = p.held_s;
  j["soak_s"] = p.soak_s;
  j["elapsed_s"] = p.elapsed_s;
  j["time_utc"] = store::utc_now();
  return j.dump();
}

// The soak as the run's events record it once a station-minute.
std::string soak_message(const SoakProgress& p, double tolerance_C) {
  return fmt::format(
      "soaking at {} degC: chamber {:.3f} degC ({:+.3f} degC), within {} degC for {:.0f} of "
      "{:.0f} s, {:.0f} s since the set point",
      p.set_C, p.temperature_C, p.distance_C, tolerance_C, p.held_s, p.soak_s, p.elapsed_s);
}

// Sets the chamber and waits until it has stayed within the tolerance for the soak time.
// Times are the station's (Timeline), so that a simulated chamber soaks the same way however
// the host schedules the polls.
void soak(instruments::Chamber& chamber, const StationFile& station, double set_C, store::Store& db,
          long run_id, const SequencerHooks& h, Timeline& time) {
  const ChamberSpec& spec = *station.chamber;
  chamber.set_point_C(set_C);
  db.add_event(run_id, "chamber", fmt::format("set point {} degC", set_C));
  const double start_s = time.now_s();
  std::optional<double> within_since_s;
  double next_minute_s = 0.0;  // of the station's clock: a soak event at its start and each minute
  std::optional<Clock::time_point> last_state;  // the chamber's state last stored (host)
  while (!time.stopping()) {
    const double t = chamber.temperature_C();
    const double now_s = time.now_s();
    const bool within = std::abs(t - set_C) <= spec.soak_tolerance_C;
    if (!within) within_since_s.reset();
    if (within && !within_since_s) within_since_s = now_s;
    const double held = within ? now_s - *within_since_s : 0.0;
    const SoakProgress progress{
        set_C, t, t - set_C, std::min(held, spec.soak_s), spec.soak_s, now_s - start_s};
    const bool soaked = within && held >= spec.soak_s;
    // For a viewer in another process; a committed write costs a sync, so at most once a wall
    // second (the chamber is polled every poll_interval_s), and always at the end of the soak.
    const auto now = Clock::now();
    if (soaked || !last_state || now - *last_state >= std::chrono::seconds(1)) {
      db.save_result(run_id, "chamber", chamber_state_json(progress, soaked));
      last_state = now;
    }
    if (progress.elapsed_s >= next_minute_s) {
      db.add_event(run_id, "soak", soak_message(progress, spec.soak_tolerance_C));
      next_minute_s += 60.0;
    }
    if (h.soak) h.soak(progress);
    if (soaked) {
      db.add_event(run_id, "chamber",
                   fmt::format("soaked at {} degC ({:.4f} degC read) after {:.0f} s", set_C, t,
                               progress.elapsed_s));
      return;
    }
    if (progress.elapsed_s > spec.soak_timeout_s) {
      throw instruments::InstrumentError(
          instruments::FaultKind::timeout, "chamber",
          fmt::format("not within {} degC of {} degC for {} s inside soak_timeout_s = {} s (last "
                      "read {:.3f} degC)",
                      spec.soak_tolerance_C, set_C, spec.soak_s, spec.soak_timeout_s, t));
    }
    time.wait_until_s(now_s + poll_s(station));  // the clock as read above: one query a poll
  }
}

struct Measured {
  std::vector<double> values;
  double head_deg = 0.0;  ///< the head's reading after the samples were taken
  instruments::ActiveSettings dmm;
  double late_s = 0.0;  ///< a record's reading: how long after its time it was taken (station s)
};

// One step's samples, taken with the head verified at the planned angle before and after them:
// a head restarted or moved during the reading (its controller power-cycled, say) would
// otherwise leave samples at another angle behind a position checked before them.
std::optional<Measured> measure_step(instruments::Voltmeter& dmm, instruments::Positioner& head,
                                     const StationFile& station, const calibration::Step& step,
                                     double settle_s, store::Store& db, long run_id,
                                     Timeline& time) {
  for (int attempt = 0;; ++attempt) {
    if (!move_verified(head, station, step, settle_s, db, run_id, time)) return std::nullopt;
    Measured m;
    m.values = dmm.read();
    m.dmm = dmm.active();
    m.head_deg = head.position_deg();
    const double off = angle_difference_deg(m.head_deg, step.angle_deg);
    if (std::abs(off) <= station.position_tolerance_deg) return m;
    const std::string what =
        fmt::format("step {}: after the samples the head reports {} deg for the planned {} deg",
                    step.index + 1, m.head_deg, step.angle_deg);
    if (attempt >= station.move_retries) {
      throw instruments::InstrumentError(instruments::FaultKind::instrument, "positioner",
                                         what + "; the samples are not kept");
    }
    db.add_event(run_id, "position", what + "; the samples are discarded and the step taken again");
  }
}

// The unit's temperature now: the thermometer's, else the chamber's air, else none.
std::optional<double> temperature_now(const Environment& env) {
  if (env.thermometer != nullptr) return env.thermometer->temperature_C();
  if (env.chamber != nullptr) return env.chamber->temperature_C();
  return std::nullopt;
}

// A step's samples as stored, with what was verified of them.
std::vector<store::Reading> readings_of(const calibration::Step& s,
                                        const calibration::Sequence& sequence, const Measured& m,
                                        std::optional<double> temperature,
                                        const SequencerHooks& hooks) {
  const std::string now = hooks.clock ? hooks.clock() : store::utc_now();
  std::vector<store::Reading> readings;
  for (std::size_t i = 0; i < m.values.size(); ++i) {
    readings.push_back({s.index, s.repeat, s.angle_deg, s.direction, sequence.mounting,
                        static_cast<long>(i), m.values[i], m.head_deg, temperature, now,
                        m.dmm.range_V, m.dmm.nplc});
  }
  return readings;
}

// The station's clock as its readings show it: a step stamped before the readings stored
// before it (the clock moved back, between an interruption and the resume, say) and readings
// dated ahead of this computer's clock are recorded as events of the run, once each kind per
// start, so that the report shows them and a certificate is not issued over them unnoticed.
struct ClockWatch {
  std::string latest;  ///< the latest time stored so far
  bool back_noted = false;
  bool ahead_noted = false;

  void start(const store::Store& db, long run_id) {
    for (const auto& r : db.readings(run_id)) latest = std::max(latest, r.time_utc);
  }

  void check(const std::vector<store::Reading>& step, bool first_after_resume, store::Store& db,
             long run_id) {
    if (step.empty()) return;
    const store::Reading& r = step.front();
    if (!back_noted && !latest.empty() && r.time_utc < latest) {
      db.add_event(run_id, "clock_jump",
                   store::clock_moved_back(r, latest) +
                       (first_after_resume ? " between the interruption and the resume" : ""));
      back_noted = true;
    }
    if (!ahead_noted) {
      const std::vector<std::string> ahead = store::clock_findings({r}, store::utc_now());
      if (!ahead.empty()) {
        db.add_event(run_id, "clock_jump", ahead.front());
        ahead_noted = true;
      }
    }
    for (const auto& x : step) latest = std::max(latest, x.time_utc);
  }
};

// The time soaks took since this start or resume, and how many are still to come.
struct SoakTally {
  double wall_s = 0.0;
  int done = 0;
  int ahead = 0;
  double planned_wall_s = 0.0;  ///< the plan's soak_s on the wall clock, before the first
};

int soaks_after(const std::vector<calibration::Step>& steps, std::size_t k) {
  int n = 0;
  for (std::size_t i = k + 1; i < steps.size(); ++i) n += steps[i].set_C != steps[i - 1].set_C;
  return n;
}

Progress progress(const RunResult& out, const calibration::Step& s, long done_at_start,
                  Clock::time_point start, const SoakTally& soaks) {
  Progress p;
  p.done = out.steps_done;
  p.total = out.steps_total;
  p.repeat = s.repeat;
  p.angle_deg = s.angle_deg;
  p.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  const double per_step =
      (p.elapsed_s - soaks.wall_s) / static_cast<double>(out.steps_done - done_at_start);
  const double per_soak = soaks.done > 0 ? soaks.wall_s / soaks.done : soaks.planned_wall_s;
  p.eta_s =
      per_step * static_cast<double>(out.steps_total - out.steps_done) + per_soak * soaks.ahead;
  return p;
}

// Switches the unit's supply on at its setting and waits its stabilisation time; nothing without
// a supply. Throws InstrumentError when the supply refuses.
void power_on(instruments::PowerSupply& supply, const SupplySpec& spec, store::Store& db,
              long run_id, Timeline& time) {
  supply.configure(spec.settings);
  supply.output(true);
  const instruments::SupplyReading r = supply.measure();
  db.add_event(run_id, "supply",
               fmt::format("unit powered: {} set to {} V, limit {} A; reads {:.4f} V, {:.4f} A",
                           spec.settings.output, spec.settings.voltage_V,
                           spec.settings.current_limit_A, r.voltage_V, r.current_A));
  time.wait_s(spec.stabilise_s);
}

// Switches the unit's supply off, however the run ended; a supply that cannot be switched off
// is said in the events and in the run's reason, for the operator to switch it off by hand.
void power_off(instruments::PowerSupply& supply, store::Store& db, long run_id, RunResult& out) {
  try {
    supply.output(false);
    db.add_event(run_id, "supply", "unit switched off");
  } catch (const Error& e) {
    const std::string why = std::string("the unit's supply could not be switched off: ") +
                            e.what() + "; switch it off by hand";
    out.reason = out.reason.empty() ? why : out.reason + "; " + why;
    try {
      db.add_event(run_id, "fault", why);
      if (out.status != store::RunStatus::running) db.set_status(run_id, out.status, out.reason);
    } catch (const Error&) {
      // The database failed too: the caller still has the reason.
    }
  }
}

// A turn-on of a turn-on repeatability test: the unit off for the cool-down, on again at the
// supply's setting, and stabilised before the run's first reading.
void power_cycle(instruments::PowerSupply& supply, const SupplySpec& spec,
                 const calibration::Sequence::TurnOn& turn_on, long run, store::Store& db,
                 long run_id, Timeline& time) {
  supply.output(false);
  time.wait_s(turn_on.cool_down_s);
  if (time.stopping()) return;
  supply.configure(spec.settings);
  supply.output(true);
  const instruments::SupplyReading r = supply.measure();
  db.add_event(
      run_id, "turn_on",
      fmt::format("run {}: off for {:g} s, on again ({:.4f} V, {:.4f} A), stabilising "
                  "for {:g} s",
                  run, turn_on.cool_down_s, r.voltage_V, r.current_A, turn_on.stabilise_s));
  time.wait_s(turn_on.stabilise_s);
}

// A warm-up's turn-on: the unit off for the cool-down and on again, the record timed from the
// moment it is switched on. Everything slow (the event, reading the supply back) is done
// before that moment or after the record, so that the first reading is taken at the turn-on.
// Returns the station's time of the turn-on.
std::optional<double> warm_up_turn_on(instruments::PowerSupply& supply, const SupplySpec& spec,
                                      double cool_down_s, long run, store::Store& db, long run_id,
                                      Timeline& time) {
  supply.output(false);
  time.wait_s(cool_down_s);
  if (time.stopping()) return std::nullopt;
  supply.configure(spec.settings);
  db.add_event(run_id, "turn_on",
               fmt::format("run {}: off for {:g} s; switched on now, the record timed from the "
                           "turn-on",
                           run, cool_down_s));
  supply.output(true);
  return time.now_s();
}

// A record's reading at its due time. The head is not moved between a record's readings (the
// run's first step put it there), but its angle is verified after the samples as at any step;
// how late it was taken is returned with it.
std::optional<Measured> measure_when_due(instruments::Voltmeter& dmm, instruments::Positioner& head,
                                         const StationFile& station, const calibration::Step& step,
                                         double due_s, Timeline& time) {
  time.wait_until_s(due_s);
  if (time.stopping()) return std::nullopt;
  const double late_s = time.now_s() - due_s;
  Measured m;
  m.values = dmm.read();
  m.dmm = dmm.active();
  m.head_deg = head.position_deg();
  const double off = angle_difference_deg(m.head_deg, step.angle_deg);
  if (std::abs(off) > station.position_tolerance_deg) {
    throw instruments::InstrumentError(
        instruments::FaultKind::instrument, "positioner",
        fmt::format("step {}: during the record the head reports {} deg for the planned {} deg; "
                    "the samples are not kept",
                    step.index + 1, m.head_deg, step.angle_deg));
  }
  m.late_s = late_s;
  return m;
}

// A record's reading taken more than half an interval late is an event: its time is the
// stamp's, not the one it was due at.
void note_if_late(const Measured& m, const calibration::Step& step, double interval_s,
                  store::Store& db, long run_id) {
  if (!(m.late_s > interval_s / 2.0)) return;
  db.add_event(run_id, "late",
               fmt::format("step {}: read {:.3g} s after its time (interval {:g} s)",
                           step.index + 1, m.late_s, interval_s));
}

// A threshold test's steps need a head that resolves them: its commanded angles and the
// tolerance it is verified to within must be finer than the smallest step.
void check_head_resolves(const calibration::Sequence& sequence, const StationFile& station) {
  double smallest = 360.0;
  for (const calibration::ThresholdPoint& p : calibration::threshold_points(*sequence.threshold)) {
    if (!p.stepped) continue;
    const double base = std::asin(sequence.threshold->inputs_g[p.input]) * 180.0 / std::numbers::pi;
    smallest = std::min(smallest, std::abs(p.angle_deg - base));
  }
  const double resolution = std::pow(10.0, -station.head.angle_decimals);
  if (10.0 * resolution > smallest || 2.0 * station.position_tolerance_deg > smallest) {
    throw Error(
        fmt::format("the threshold test's smallest step turns the head by {:.3g} deg, which the "
                    "positioner does not resolve: it is commanded to {} decimals ({:g} deg) and "
                    "verified within {:g} deg; give angle_decimals and position_tolerance_deg "
                    "finer than a tenth and a half of the step",
                    smallest, station.head.angle_decimals, resolution,
                    station.position_tolerance_deg),
        SourceLocation{station.file, 0, 0, "positioner.angle_decimals"});
  }
}

// Refuses a plan the station cannot run: set points without a chamber, a test that switches
// the unit without a supply, steps finer than the head.
void check_station_runs(const calibration::Sequence& sequence, const StationFile& station,
                        const Environment& env) {
  if (!sequence.temperatures_C.empty() && (env.chamber == nullptr || !station.chamber)) {
    throw Error(
        "the plan's sequence has temperatures_C, but the station file has no [chamber] "
        "to set them (docs/station-file.md)",
        SourceLocation{station.file, 0, 0, "chamber"});
  }
  if (calibration::powers_per_run(sequence) && (env.supply == nullptr || !station.supply)) {
    throw Error(fmt::format("the plan has [{}], but the station file has no [supply] to switch "
                            "the unit (docs/station-file.md)",
                            sequence.turn_on ? "turn_on" : "warm_up"),
                SourceLocation{station.file, 0, 0, "supply"});
  }
  if (sequence.threshold) check_head_resolves(sequence, station);
}

RunResult run_steps(store::Store& db, long run_id, instruments::Voltmeter& dmm,
                    instruments::Positioner& head, const calibration::Sequence& sequence,
                    const StationFile& station, const SequencerHooks& hooks, Environment env,
                    Timeline& time);

}  // namespace

RunResult run_sequence(store::Store& db, long run_id, instruments::Voltmeter& dmm,
                       instruments::Positioner& head, const calibration::Sequence& sequence,
                       const StationFile& station, const SequencerHooks& hooks, Environment env) {
  Timeline time(station, env.clock, hooks);
  if (env.supply == nullptr || !station.supply) {
    return run_steps(db, run_id, dmm, head, sequence, station, hooks, env, time);
  }
  RunResult out;
  try {
    // A turn-on test powers the unit at each run (run_steps); any other run once, here.
    if (!calibration::powers_per_run(sequence))
      power_on(*env.supply, *station.supply, db, run_id, time);
    out = run_steps(db, run_id, dmm, head, sequence, station, hooks, env, time);
  } catch (const instruments::InstrumentError& e) {
    // The supply refused to power the unit: no step was taken.
    out.status = store::RunStatus::interrupted;
    out.reason = e.what();
    try {
      db.add_event(run_id, "fault", e.what());
      db.set_status(run_id, out.status, out.reason);
    } catch (const Error&) {
      // The database failed too: the run stays marked running, which a resume accepts.
    }
  } catch (...) {
    RunResult failed;
    power_off(*env.supply, db, run_id, failed);
    throw;
  }
  power_off(*env.supply, db, run_id, out);
  return out;
}

namespace {

// A run resumed part way: its readings span two starts of the unit or of the record.
void warn_resumed_mid_run(const calibration::Sequence& sequence, const calibration::Step& s,
                          store::Store& db, long run_id) {
  if (calibration::powers_per_run(sequence)) {
    db.add_event(run_id, "warning",
                 fmt::format("run {} resumes at step {} after a new turn-on: its readings span "
                             "two turn-ons",
                             s.repeat, s.index + 1));
  } else if (calibration::is_record(sequence)) {
    db.add_event(run_id, "warning",
                 fmt::format("run {} resumes its record at step {}: the record has a gap there",
                             s.repeat, s.index + 1));
  }
}

// What a run does before its first reading: a turn-on test's power cycle; a record's move to
// its position (a warm-up's before the turn-on, so that the record starts with it) and the time
// its readings count from (station seconds). False when a stop was asked meanwhile.
bool begin_run(instruments::Positioner& head, const Environment& env, const StationFile& station,
               const calibration::Sequence& sequence, const calibration::Step& s, store::Store& db,
               long run_id, Timeline& time, double& record_start_s) {
  if (sequence.turn_on) {
    power_cycle(*env.supply, *station.supply, *sequence.turn_on, s.repeat, db, run_id, time);
  }
  if (env.level != nullptr) {
    db.add_event(
        run_id, "level",
        fmt::format("run {}: base tilt {:.3f} urad", s.repeat, env.level->tilt_rad() * 1e6));
  }
  if (!s.due_s) return !time.stopping();
  if (!move_verified(head, station, s, sequence.settle_s, db, run_id, time)) return false;
  // Resumed part way, the rest of the record keeps its spacing from here (a warm-up's from a
  // new turn-on: the unit is off until it).
  record_start_s = time.now_s() - *s.due_s;
  if (sequence.warm_up) {
    const auto on = warm_up_turn_on(*env.supply, *station.supply, sequence.warm_up->cool_down_s,
                                    s.repeat, db, run_id, time);
    if (!on) return false;
    record_start_s = *on - *s.due_s;
  }
  return !time.stopping();
}

RunResult run_steps(store::Store& db, long run_id, instruments::Voltmeter& dmm,
                    instruments::Positioner& head, const calibration::Sequence& sequence,
                    const StationFile& station, const SequencerHooks& hooks, Environment env,
                    Timeline& time) {
  const std::vector<calibration::Step> steps = calibration::expand(sequence);
  check_station_runs(sequence, station, env);
  RunResult out;
  out.steps_total = static_cast<long>(steps.size());
  // Steps commit whole and in order: the next step is the one after the last stored.
  const long done = db.next_step(run_id);
  const long stored = db.readings_count(run_id);
  if (stored != done * sequence.samples || done > out.steps_total) {
    throw Error(fmt::format("run {}: the database holds {} readings up to step {}, which is not "
                            "what this plan ({} samples per step, {} steps) writes",
                            run_id, stored, done, sequence.samples, out.steps_total),
                SourceLocation{db.path(), 0, 0, ""});
  }
  out.steps_done = done;
  if (done > 0)
    db.add_event(run_id, "resumed", fmt::format("from step {} of {}", done + 1, steps.size()));
  db.set_status(run_id, store::RunStatus::running, "");

  auto interrupted = [&](const std::string& kind, const std::string& why) {
    out.status = store::RunStatus::interrupted;
    out.reason = why;
    try {
      db.add_event(run_id, kind, why);
      db.set_status(run_id, store::RunStatus::interrupted, why);
    } catch (const Error&) {
      // The database itself failed (a full disk): the run stays marked running, which a
      // resume accepts as well; the reason goes to the caller.
    }
    return out;
  };

  const auto start = Clock::now();
  double record_start_s = time.now_s();  // a record's first reading is due then
  SoakTally soaks;
  ClockWatch clock;
  clock.start(db, run_id);
  if (station.chamber) soaks.planned_wall_s = station.chamber->soak_s / station.clock_scale;
  try {
    instruments::VoltmeterSettings settings = station.dmm;
    settings.samples = sequence.samples;
    dmm.configure(settings);
    if (const double warm_s = calibration::warm_up_before_s(sequence);
        warm_s > 0.0 && done < out.steps_total) {
      db.add_event(run_id, "warm_up",
                   fmt::format("the unit on for {:g} s before the first reading", warm_s));
      time.wait_s(warm_s);
    }
    for (std::size_t k = static_cast<std::size_t>(done); k < steps.size(); ++k) {
      if (stopping(hooks)) return interrupted("interrupted", "stopped by the operator");
      const calibration::Step& s = steps[k];
      const bool new_set_point =
          s.set_C && (k == static_cast<std::size_t>(done) || steps[k - 1].set_C != s.set_C);
      if (new_set_point) {
        const auto soak_start = Clock::now();
        soak(*env.chamber, station, *s.set_C, db, run_id, hooks, time);
        soaks.wall_s += std::chrono::duration<double>(Clock::now() - soak_start).count();
        ++soaks.done;
      }
      soaks.ahead = soaks_after(steps, k);
      const bool new_run = k == static_cast<std::size_t>(done) || steps[k - 1].repeat != s.repeat;
      if (new_run) {
        if (k > 0 && steps[k - 1].repeat == s.repeat) warn_resumed_mid_run(sequence, s, db, run_id);
        if (!begin_run(head, env, station, sequence, s, db, run_id, time, record_start_s)) {
          return interrupted("interrupted", "stopped by the operator");
        }
      }
      if (stopping(hooks)) return interrupted("interrupted", "stopped by the operator");
      const std::optional<Measured> m =
          s.due_s ? measure_when_due(dmm, head, station, s, record_start_s + *s.due_s, time)
                  : measure_step(dmm, head, station, s, sequence.settle_s, db, run_id, time);
      if (!m) return interrupted("interrupted", "stopped by the operator");
      const std::vector<store::Reading> stamped =
          readings_of(s, sequence, *m, temperature_now(env), hooks);
      clock.check(stamped, done > 0 && k == static_cast<std::size_t>(done), db, run_id);
      db.add_readings(run_id, stamped);
      note_if_late(*m, s, calibration::record_interval_s(sequence), db, run_id);
      out.steps_done = s.index + 1;
      if (hooks.heartbeat) hooks.heartbeat();
      if (hooks.progress) hooks.progress(progress(out, s, done, start, soaks));
    }
  } catch (const instruments::InstrumentError& e) {
    return interrupted("fault", e.what());
  } catch (const Error& e) {
    // The database refused a write (e.g. the disk is full): nothing of this step was stored.
    return interrupted("storage", e.what());
  }
  out.status = store::RunStatus::complete;
  db.set_status(run_id, store::RunStatus::complete, "");
  return out;
}

}  // namespace

}  // namespace accelcal::station
