// `criminowl check --tolerance derived` and `--search N`, run as a user runs them: the table's
// derived columns, the worst-case search's report, and bad values refused with exit 2.
#include <catch2/catch.hpp>

#include <string>

#include "tests/support/cli_support.hpp"

using namespace criminowl::test;
using Catch::Matchers::Contains;

TEST_CASE("cli: check --tolerance derived adds the envelope's columns and passes on gl", "[cli][derived][gpu]") {
  const Scratch dir;
  const auto run = run_cli(dir, "check smoothpulse eye --samples 5000 --backend gl --tolerance derived --csv d.csv");
  INFO(run.out << run.err);
  REQUIRE(run.code == 0);
  CHECK_THAT(run.out, Contains("env ulp max/med"));
  CHECK_THAT(run.out, Contains("tightness"));
  CHECK_THAT(run.out, Contains("undecided"));
  CHECK_THAT(run.out, Contains("derived"));
  const std::string csv = contents(dir.work / "d.csv");
  CHECK_THAT(csv, Contains("derived_max_width,derived_median_width"));
  CHECK_THAT(csv, Contains("smoothpulse,gl,"));
}

TEST_CASE("cli: check --search reports random sampling's and the climb's worst cases", "[cli][derived][gpu]") {
  const Scratch dir;
  const auto run = run_cli(dir, "check spte --samples 2000 --backend gl --search 4000");
  INFO(run.out << run.err);
  REQUIRE(run.code == 0);
  CHECK_THAT(run.out, Contains("worst-case search (4000 evaluations each"));
  CHECK_THAT(run.out, Contains("spte, abs error on gl: random sampling"));
  CHECK_THAT(run.out, Contains("spte, derived width: random sampling"));
  CHECK_THAT(run.out, Contains("search's worst at edge0="));
}

TEST_CASE("cli: bad --search and --tolerance values exit 2 naming them", "[cli][derived]") {
  const Scratch dir;
  for (const char* args : {"check spte --search 0", "check spte --search -3", "check spte --search x",
                           "check spte --tolerance derived,derived", "check spte --search 100 --differential"}) {
    const auto run = run_cli(dir, args);
    INFO(args << "\n" << run.out << run.err);
    CHECK(run.code == 2);
    CHECK(run.out.empty());
    CHECK_FALSE(run.err.empty());
  }
}
