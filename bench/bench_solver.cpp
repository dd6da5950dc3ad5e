// Solver benchmark: a fixed case for a fixed number of steps, on each of the
// given thread counts, repeated; prints medians of particle-steps per
// second, time per simulated second, bytes per particle and where the time
// goes, pass by pass.
//
//   wecopt_bench [CASE.json] [--steps N] [--threads 1,2] [--repeats 3] [--full]
//                [--dx D] [--set KEY=VALUE]
//
// --full runs the case to its end time instead (the dam-break target of
// issue 10: wall time for the whole 0.5 s). --dx refines or coarsens the
// case (the linearity in N of issue 10: dam break at dx 0.01, 0.005,
// 0.0025); --set overrides one numerics field, e.g.
// --set pair_precision=float.
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <optional>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "wecopt/solver/simulation.hpp"

using namespace wecopt;

namespace {

struct Sample {
  double wall, cpu, particle_steps_per_s, pairs_per_s, sim_time;
  long steps;
  PassTimes passes;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// CPU seconds of all threads: on a shared machine the wall time of a
// 1-thread run includes other processes' time slices, its CPU time does not.
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

Sample run_once(const Case& c, long steps, bool full) {
  Simulation sim(c);
  for (int i = 0; i < 10 && !full; ++i) sim.advance();  // warm caches and lists
  const PassTimes before = sim.pass_times();
  const double t_start = sim.time();
  const long s0 = sim.steps();
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = process_cpu_seconds();
  if (full)
    while (sim.time() < c.end_time) sim.advance();
  else
    for (long s = 0; s < steps; ++s) sim.advance();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = process_cpu_seconds() - cpu0;
  const long n = sim.steps() - s0;
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) pairs += sim.neighbours().count(i);
  Sample out{wall, cpu, double(sim.particles().size()) * n / wall, double(pairs) * n / wall, sim.time() - t_start, n, {}};
  const auto a = sim.pass_times().values(), b = before.values();
  double* dst = &out.passes.search;
  for (std::size_t k = 0; k < a.size(); ++k) dst[k] = a[k] - b[k];
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = "bench/bench_50k.json";
  long steps = 200;
  int repeats = 3;
  bool full = false;
  std::optional<double> dx;
  std::vector<std::pair<std::string, std::string>> numerics;
  std::vector<int> threads{1, 2};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--steps" && i + 1 < argc) steps = std::stol(argv[++i]);
    else if (a == "--repeats" && i + 1 < argc) repeats = std::stoi(argv[++i]);
    else if (a == "--full") full = true;
    else if (a == "--dx" && i + 1 < argc) dx = std::stod(argv[++i]);
    else if (a == "--set" && i + 1 < argc) {
      const std::string kv = argv[++i];
      const auto eq = kv.find('=');
      if (eq == std::string::npos) {
        std::fprintf(stderr, "--set needs KEY=VALUE, got %s\n", kv.c_str());
        return 2;
      }
      numerics.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    }
    else if (a == "--threads" && i + 1 < argc) {
      threads.clear();
      std::stringstream ss(argv[++i]);
      for (std::string t; std::getline(ss, t, ',');) threads.push_back(std::stoi(t));
    } else if (a == "--help") {
      std::printf("usage: wecopt_bench [CASE.json] [--steps N] [--threads 1,2] [--repeats 3] [--full] [--dx D] "
                  "[--set KEY=VALUE]\n");
      return 0;
    } else path = a;
  }
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "cannot open case file %s\n", path.c_str());
    return 2;
  }
  nlohmann::json j = nlohmann::json::parse(in);
  if (dx) j["dx"] = *dx;
  // A value that reads as JSON (a number, true) is taken as such, else as a string.
  for (const auto& [key, value] : numerics)
    j["numerics"][key] = nlohmann::json::accept(value) ? nlohmann::json::parse(value) : nlohmann::json(value);
  const Case c = parse_case(j);
  {
    Simulation probe(c);
    std::printf("case %s: %zu particles (%zu fluid), c0 = %.2f m/s, %zu bytes/particle\n", c.name.c_str(),
                probe.particles().size(), probe.fluid_count(), probe.speed_of_sound(), probe.bytes_per_particle());
  }
  double base = 0;
  for (int t : threads) {
    omp_set_num_threads(t);
    std::vector<double> pss, wall, cpu, per_sim_s, pairs;
    std::vector<std::array<double, PassTimes::names.size()>> passes;
    for (int r = 0; r < repeats; ++r) {
      const Sample s = run_once(c, steps, full);
      pss.push_back(s.particle_steps_per_s);
      wall.push_back(s.wall);
      cpu.push_back(s.cpu);
      pairs.push_back(s.pairs_per_s);
      per_sim_s.push_back(s.wall / s.sim_time);
      passes.push_back(s.passes.values());
      std::printf("  threads %d run %d: %ld steps, %.2f s wall, %.2f s CPU, %.3g particle-steps/s\n", t, r + 1,
                  s.steps, s.wall, s.cpu, s.particle_steps_per_s);
    }
    const double m = median(pss);
    if (t == threads.front()) base = m;
    std::printf("threads %d: median %.3g particle-steps/s, %.3g pair-interactions/s, %.1f s wall per simulated s, "
                "median wall %.2f s, median CPU %.2f s, speed-up %.2fx\n",
                t, m, median(pairs), median(per_sim_s), median(wall), median(cpu), m / base);
    std::printf("  passes (median s):");
    for (std::size_t k = 0; k < PassTimes::names.size(); ++k) {
      std::vector<double> v;
      for (const auto& p : passes) v.push_back(p[k]);
      std::printf(" %s %.2f", PassTimes::names[k], median(v));
    }
    std::printf("\n");
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("peak memory %.1f MiB\n", ru.ru_maxrss / 1024.0);
}
