// wecopt sim CASE.json --out DIR [--threads N]
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "commands.hpp"
#include "progress_line.hpp"
#include "wecopt/solver/case.hpp"
#include "wecopt/solver/error.hpp"
#include "wecopt/solver/field_reader.hpp"
#include "wecopt/solver/run.hpp"

namespace wecopt::cli {

namespace {

std::atomic<bool> interrupted{false};
void on_signal(int) { interrupted = true; }

// The run's progress as one small JSON file, replaced whole (write, then
// rename) so that a reader on another machine never sees half of it: how
// a cluster executor follows a job it cannot call back.
void write_progress_file(const std::string& path, const Progress& p) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << nlohmann::json{{"time", p.time},
                          {"end_time", p.end_time},
                          {"step", p.step},
                          {"wall_seconds", p.wall_seconds},
                          {"unix_time", std::chrono::duration<double>(
                                            std::chrono::system_clock::now().time_since_epoch())
                                            .count()}}
               .dump()
        << "\n";
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
}

void sim_usage(FILE* to) {
  std::fprintf(to,
               "usage: wecopt sim CASE.json --out DIR [--threads N] [--checkpoint SECONDS] [--fresh]\n\n"
               "Runs one case and writes DIR/results.h5 (gauge series and particle snapshots),\n"
               "DIR/results.xdmf (open it in ParaView) and DIR/summary.json.\n\n"
               "  --out DIR            where the results go (created if missing)\n"
               "  --threads N          OpenMP threads (default: all cores)\n"
               "  --checkpoint S       write a restart point every S wall seconds (default 300)\n"
               "  --fresh              ignore a checkpoint left in DIR and start at t = 0\n"
               "  --max-steps N        stop after N steps (for timing)\n"
               "  --progress-file F    keep F up to date with the simulated time (JSON), for\n"
               "                       a scheduler that watches the run from elsewhere\n"
               "Ctrl-C stops the run after the current step and leaves a checkpoint;\n"
               "running the same command again continues from it.\n"
               "Exit status: 0 done, 1 unstable run, 2 bad case or usage, 3 another error that\n"
               "may pass (I/O, an unreadable checkpoint), 130 interrupted.\n");
}

}  // namespace

int sim_main(int argc, char** argv) {
  std::string case_path, out, progress_file;
  RunOptions options;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "wecopt sim: %s needs a value\n", name);
        std::exit(2);
      }
      return argv[++i];
    };
    try {
      if (a == "--help" || a == "-h") {
        sim_usage(stdout);
        return 0;
      } else if (a == "--out") out = value("--out");
      else if (a == "--threads") options.threads = std::stoi(value("--threads"));
      else if (a == "--checkpoint") options.checkpoint_interval = std::stod(value("--checkpoint"));
      else if (a == "--max-steps") options.max_steps = std::stol(value("--max-steps"));
      else if (a == "--fresh") options.resume = false;
      else if (a == "--progress-file") progress_file = value("--progress-file");
      else if (!a.empty() && a[0] == '-') {
        std::fprintf(stderr, "wecopt sim: unknown option %s\n", a.c_str());
        sim_usage(stderr);
        return 2;
      } else if (case_path.empty()) case_path = a;
      else {
        std::fprintf(stderr, "wecopt sim: one case file only (got %s and %s)\n", case_path.c_str(), a.c_str());
        return 2;
      }
    } catch (const std::exception&) {
      std::fprintf(stderr, "wecopt sim: %s needs a number\n", a.c_str());
      return 2;
    }
  }
  if (case_path.empty() || out.empty()) {
    sim_usage(stderr);
    return 2;
  }
  options.out_dir = out;
  options.cancel = &interrupted;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    const Case c = load_case_file(case_path);
    ProgressLine line(c.name);
    options.on_progress = [&](const Progress& p) {
      line.update(p);
      if (!progress_file.empty()) write_progress_file(progress_file, p);
    };
    options.on_warning = [&](const std::string& w) { std::fprintf(stderr, "\nwecopt sim: warning: %s\n", w.c_str()); };
    const auto summary = run_case(c, options);
    line.finish();
    std::printf("%s: %ld steps, %.3g s simulated in %.1f s wall, %.3g particle-steps/s, %d threads\n",
                c.name.c_str(), summary["steps"].get<long>(), summary["simulated_time"].get<double>(),
                summary["wall_seconds"].get<double>(), summary["particle_steps_per_second"].get<double>(),
                summary["threads"].get<int>());
    std::printf("results in %s\n", out.c_str());
    return 0;
  } catch (const CaseError& e) {
    std::fprintf(stderr, "wecopt sim: %s is not a valid case:\n%s", case_path.c_str(), format_errors(e.errors()).c_str());
    return 2;
  } catch (const SimulationError& e) {
    std::fprintf(stderr, "\nwecopt sim: %s\nresults up to that point are in %s\n", e.what(), out.c_str());
    return 1;
  } catch (const Cancelled&) {
    std::fprintf(stderr, "\nwecopt sim: interrupted; run the same command again to continue from the checkpoint\n");
    return 130;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nwecopt sim: %s\n", e.what());
    return 3;
  }
}

}  // namespace wecopt::cli
