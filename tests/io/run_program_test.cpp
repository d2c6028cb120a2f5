// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/run_program.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>

#include "kernel/error.h"

namespace vtm::io {

TEST_CASE("io/run_program: exit code and output, with and without a timeout", "[io][unit]") {
  for (const double timeout : {0.0, 30.0}) {
    INFO("timeout " << timeout);
    const ProgramResult r = run_program({"sh", "-c", "echo out; echo err >&2; exit 3"}, {.unset_env = {}, .timeout_s = timeout});
    CHECK(r.exit_code == 3);
    CHECK(r.signal == 0);
    CHECK_FALSE(r.timed_out);
    CHECK(r.output == "out\nerr\n");
  }
}

TEST_CASE("io/run_program: a child that kills itself reports the signal", "[io][unit]") {
  const ProgramResult r = run_program({"sh", "-c", "echo before; kill -SEGV $$"}, {.unset_env = {}, .timeout_s = 30});
  CHECK(r.exit_code == -1);
  CHECK(r.signal == SIGSEGV);
  CHECK_FALSE(r.timed_out);
  CHECK(r.output == "before\n");
}

TEST_CASE("io/run_program: a hanging child and its children are killed after the timeout", "[io][unit]") {
  const auto t0 = std::chrono::steady_clock::now();
  // The grandchild (sleep) holds the pipe too: only killing the whole group ends the read.
  const ProgramResult r = run_program({"sh", "-c", "echo started; sleep 30 & sleep 30; echo never"}, {.unset_env = {}, .timeout_s = 0.5});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(r.timed_out);
  CHECK(r.signal == SIGKILL);
  CHECK(r.output == "started\n");
  CHECK(s >= 0.5);
  CHECK(s < 10);
}

TEST_CASE("io/run_program: bad arguments", "[io][unit]") {
  CHECK_THROWS_AS(run_program({}), ContractError);
  CHECK_THROWS_AS(run_program({"sh", "-c", "true"}, {.unset_env = {}, .timeout_s = -1}), ContractError);
  CHECK_THROWS_WITH(run_program({"vtm-no-such-program"}), Catch::Contains("not found on PATH"));
}

}  // namespace vtm::io
