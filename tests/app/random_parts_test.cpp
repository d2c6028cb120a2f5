// SPDX-License-Identifier: AGPL-3.0-or-later
// Property test of issue 8: random thin-walled parts (tests/support/shape_generator.h, the
// development seeds 1..K) meshed by `vtmesh mesh PART -o RUN` and verified by
// `vtmesh check RUN/mesh.bdf --ref RUN/model.stl`, two parts at a time. Outcomes:
//   valid     mesh 0, check 0
//   invalid   mesh 0, check != 0: a wrong mesh reported as success (the worst case)
//   refused   mesh 1, with a message naming the part file and what is not covered
//   internal  mesh 4 or killed by a signal
//   other     any other exit code, or a step still running after 120 s
// The test fails on every invalid, internal and other part and on a refusal without a
// reason, printing the seed and the part's text (on stdout, unwrapped). Hidden from Catch2's
// default run ("[.]"): ctest registers it as one test of its own, run unless configured with
// -DVTMESH_RANDOM_PARTS=OFF (tests/CMakeLists.txt); or run
//   build/tests/app_tests "[random_parts]"
// VTMESH_RANDOM_PARTS_K (environment) sets K, 300 by default.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <thread>

#include "io/run_program.h"
#include "tests/support/shape_generator.h"
#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

struct Outcome {
  std::uint64_t seed = 0;
  std::string kind;     // valid, invalid, refused, internal, other
  std::string message;  // what went wrong, for every outcome but valid
};

std::string first_error_line(const std::string& output) {
  const auto at = output.find("error: ");
  if (at == std::string::npos) return "";
  const auto end = output.find('\n', at);
  return output.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

// A refusal names the file and says what is not covered: "error: PART: <reason>".
bool refusal_has_reason(const std::string& output, const fs::path& part) {
  const std::string line = first_error_line(output), head = "error: " + part.string() + ": ";
  return line.rfind(head, 0) == 0 && line.size() >= head.size() + 15;
}

Outcome classify(std::uint64_t seed, const fs::path& part, const io::ProgramResult& mesh,
                 const io::ProgramResult* check) {
  Outcome o{seed, "other", ""};
  if (mesh.timed_out || (check && check->timed_out)) o.message = "still running after 120 s";
  else if (mesh.signal != 0) o.kind = "internal", o.message = fmt::format("mesh killed by signal {}", mesh.signal);
  else if (mesh.exit_code == 4) o.kind = "internal", o.message = first_error_line(mesh.output);
  else if (mesh.exit_code == 1) {
    o.kind = "refused", o.message = first_error_line(mesh.output);
    if (!refusal_has_reason(mesh.output, part)) o.kind = "other", o.message = "refused without a reason: " + mesh.output;
  } else if (mesh.exit_code != 0) o.message = fmt::format("mesh exited {}: {}", mesh.exit_code, mesh.output);
  else if (check && check->signal == 0 && check->exit_code == 0) o.kind = "valid";
  else if (check && check->signal == 0 && check->exit_code == 1) o.kind = "invalid", o.message = check->output;
  else o.message = check ? fmt::format("check exited {}: {}", check->exit_code, check->output) : "check not run";
  return o;
}

Outcome run_part(std::uint64_t seed, const fs::path& dir) {
  const fs::path part = dir / fmt::format("part_{}.scad", seed), run = dir / fmt::format("run_{}", seed);
  std::ofstream(part) << test::random_part(seed).to_scad();
  const std::string bin = test::vtmesh_binary().string();
  const io::RunOptions limit{.unset_env = {}, .timeout_s = 120};
  const io::ProgramResult mesh = io::run_program({bin, "mesh", part.string(), "-o", run.string()}, limit);
  std::optional<io::ProgramResult> check;
  if (mesh.exit_code == 0 && !mesh.timed_out)
    check = io::run_program({bin, "check", (run / "mesh.bdf").string(), "--ref", (run / "model.stl").string()}, limit);
  std::error_code ec;
  fs::remove_all(run, ec);
  return classify(seed, part, mesh, check ? &*check : nullptr);
}

std::uint64_t part_count() {
  const char* k = std::getenv("VTMESH_RANDOM_PARTS_K");
  return k && std::atoll(k) > 0 ? static_cast<std::uint64_t>(std::atoll(k)) : 300;
}

}  // namespace

TEST_CASE("app/random_parts: random thin-walled parts mesh valid or are refused with a reason",
          "[.][random_parts][slow]") {
  const std::uint64_t K = part_count();
  test::TempDir tmp("vtm-random-parts");
  std::vector<Outcome> outcomes(K);
  std::atomic<std::uint64_t> next{0};
  const auto worker = [&] {
    for (std::uint64_t i = next++; i < K; i = next++) outcomes[i] = run_part(i + 1, tmp.path());
  };
  std::thread a(worker), b(worker);
  a.join(), b.join();

  std::map<std::string, int> counts;
  for (const Outcome& o : outcomes) ++counts[o.kind];
  std::string summary = fmt::format("{} random parts (seeds 1..{}):", K, K);
  for (const char* kind : {"valid", "invalid", "refused", "internal", "other"})
    summary += fmt::format(" {} {}", kind, counts[kind]);
  WARN(summary);
  for (const Outcome& o : outcomes) {
    if (o.kind == "valid" || o.kind == "refused") continue;
    // The part's text unwrapped (Catch2 wraps its messages), ready to copy into a file.
    std::cout << fmt::format("---- seed {}: {} (build/tests/vtmesh_shapes {} prints it)\n{}", o.seed, o.kind, o.seed,
                             test::random_part(o.seed).to_scad());
    INFO("seed " << o.seed << ": " << o.kind << "\n" << o.message.substr(0, 2000));
    FAIL_CHECK(o.kind);
  }
  CHECK(counts["valid"] + counts["refused"] == static_cast<int>(K));
}
