// Benchmarks of one complete fast-time approach (calm.toml: about an hour and a half of
// simulated time, with the stern tug, the LQ mooring master and continuous contact
// detection), the unit of work of a campaign, by the reference integrator (RK4, dt 0.5 s)
// and the adaptive one (approach.hpp Integrator). Counters: the run's steps and derivative
// evaluations, seconds of CPU per simulated hour (aim: <= 2 ms) and per step (the full
// step: master, tugs, hawser, contact and the ship; compare it with BM_Kvlcc2StepAtSpeed,
// the bare MMG RK4 step, in the same run).
#include <benchmark/benchmark.h>

#include "engine/approach.hpp"
#include "scenarios/scenario_file.hpp"

namespace {

void run_calm(benchmark::State& state, offrisk::engine::Integrator integrator) {
  auto sc = offrisk::scenarios::load_scenario(std::string(OFFRISK_SOURCE_DIR) + "/scenarios/cases/calm.toml");
  sc.model.scenario.integrator = integrator;
  offrisk::engine::Outcome out;
  for (auto _ : state) {
    out = offrisk::engine::simulate_approach(sc.model, sc.run);
    benchmark::DoNotOptimize(out.min_distance);
  }
  using benchmark::Counter;
  state.counters["simulated_s"] = out.end_time;
  state.counters["steps"] = static_cast<double>(out.steps);
  state.counters["evaluations"] = static_cast<double>(out.evaluations);
  // inverted rates: CPU seconds per simulated hour, per step
  state.counters["s_per_sim_hour"] = Counter(out.end_time / 3600.0, Counter::kIsIterationInvariantRate | Counter::kInvert);
  state.counters["s_per_step"] = Counter(static_cast<double>(out.steps), Counter::kIsIterationInvariantRate | Counter::kInvert);
}

void BM_CalmApproach(benchmark::State& state) { run_calm(state, offrisk::engine::Integrator::kRk4); }
void BM_CalmApproachAdaptive(benchmark::State& state) { run_calm(state, offrisk::engine::Integrator::kAdaptive); }

}  // namespace

BENCHMARK(BM_CalmApproach)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CalmApproachAdaptive)->Unit(benchmark::kMillisecond);
