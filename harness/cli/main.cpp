// criminowl: the command line. Parses the arguments (CLI11) and runs one command from commands.cpp.
//
// Exit codes: 0 success (and --help), 1 a check failed its tolerance, 2 any error: bad usage (CLI11's
// own parse errors included, whose codes differ), unknown function or backend, bad CSV, unreadable
// or unwritable file, no GL context, a shader that does not compile. Errors go to stderr as
// "criminowl: error: <message>"; no exception leaves main.
#include <CLI/CLI.hpp>

#include <exception>
#include <new>
#include <iostream>
#include <string>

#include "harness/cli/bake_command.hpp"
#include "harness/cli/commands.hpp"
#include "harness/cli/demo_command.hpp"
#include "harness/cli/ibl_command.hpp"
#include "harness/cli/mesh_command.hpp"
#include "harness/cli/render_command.hpp"

namespace cli = criminowl::cli;

namespace {

// CLI11 reads "-5" into an unsigned as a huge count: only plain digits are a count or a seed.
const CLI::Validator kUnsigned(
    [](std::string& text) {
      const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
      return digits ? std::string() : "expected a non-negative integer, got \"" + text + "\"";
    },
    "");

// --source, --function, --signature and --include-dir: the same options on eval and check.
void add_source_options(CLI::App* command, cli::SourceArgs& source) {
  command->add_option("--source,-s", source.file, "A GLSL file of your own that defines the function")
      ->check(CLI::ExistingFile);
  command->add_option("--function,-f", source.function, "The function in --source to use");
  command->add_option("--signature", source.signature,
                      "Which overload of --function, as \"float(vec3,float)\" (when the name is overloaded)");
  command
      ->add_option("--include-dir,-I", source.include_dirs,
                   "Where the #includes of --source are found (repeatable), before criminowl's GLSL library")
      ->allow_extra_args(false)
      ->check(CLI::ExistingDirectory);
}

int report(const std::string& message) {
  std::cerr << "criminowl: error: " << message << '\n';
  return cli::exit_error;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Evaluate and check the criminowl shader functions on the C++ mirrors and on GL.", "criminowl"};
  app.require_subcommand(1, 1);

  cli::EvalArgs eval_args;
  auto* eval = app.add_subcommand("eval", "Evaluate one function on each row of a CSV, or list them");
  auto* list = eval->add_flag("--list", eval_args.list,
                              "List the functions: name, input columns, output columns, summary (TAB separated)");
  eval->add_option("function", eval_args.function, "The function to evaluate")->excludes(list);
  eval->add_option("--backend,-b", eval_args.backend,
                   "cpu64, cpu32, gl or gl-frag (default: cpu64, or gl for a --source function)")
      ->excludes(list);
  eval->add_option("--in,-i", eval_args.in, "Input CSV: a header naming the input columns, then rows; - is stdin")
      ->capture_default_str()
      ->excludes(list);
  eval->add_option("--out,-o", eval_args.out, "Output CSV, written only when complete; - is stdout")
      ->capture_default_str()
      ->excludes(list);
  add_source_options(eval, eval_args.source);

  cli::CheckArgs check_args;
  auto* check = app.add_subcommand(
      "check", "Measure each function's error on each backend against cpu64, or against an --expected CSV");
  check->add_option("functions", check_args.functions, "Functions to check (all when none are named)");
  check->add_option("--samples,-n", check_args.samples, "Seeded random samples per function")
      ->capture_default_str()
      ->check(kUnsigned);
  check->add_option("--seed", check_args.seed, "Seed of the random samples")->capture_default_str()->check(kUnsigned);
  // One value per --backend (repeat it, or separate with commas), so that it cannot swallow names.
  check->add_option("--backend,-b", check_args.backends, "cpu64, cpu32, gl, gl-frag (default: all)")
      ->allow_extra_args(false)
      ->delimiter(',');
  check->add_option("--csv", check_args.csv, "Also write the table as CSV to this file (- is stdout)");
  check->add_option("--expected,-e", check_args.expected,
                    "A CSV of inputs and expected outputs (out or out.x, ...), computed by your reference: "
                    "compare with it instead of cpu64");
  check->add_option("--tolerance,-t", check_args.tolerance,
                    "ulp:N, abs:X or rel:X, or several joined by commas (a sample passes when one holds); "
                    "overrides the function's own");
  add_source_options(check, check_args.source);

  auto* info = app.add_subcommand("info", "Show the headless GL context and the GLSL directories");

  cli::IblArgs ibl_args;
  auto* ibl = cli::add_ibl_command(app, ibl_args);
  cli::BakeArgs bake_args;
  auto* bake = cli::add_bake_command(app, bake_args);
  cli::MeshArgs mesh_args;
  auto* mesh = cli::add_mesh_command(app, mesh_args);
  cli::RenderArgs render_args;
  auto* render = cli::add_render_command(app, render_args);
  cli::DemoArgs demo_args;
  auto* demo = cli::add_demo_command(app, demo_args);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help
    return report(std::string(e.what()) + " (see criminowl --help)");
  }

  try {
    if (*eval && !eval_args.list && !eval_args.source.function.empty()) {
      if (!eval_args.function.empty() && eval_args.function != eval_args.source.function)
        return report("two function names: " + eval_args.function + " and --function " + eval_args.source.function);
      eval_args.function = eval_args.source.function;
    }
    if (*eval) return eval_args.list ? cli::list_functions(std::cout) : cli::eval(eval_args);
    if (*check && check_args.source.file.empty() && !check_args.source.function.empty()) {
      check_args.functions.push_back(check_args.source.function);  // --function NAME names a library function
      check_args.source.function.clear();
    }
    if (*check) return cli::check(check_args, std::cout);
    if (*info) return cli::info(std::cout);
    if (*ibl) return cli::ibl(ibl_args, std::cout);
    if (*mesh) return cli::mesh(mesh_args, std::cout);
    if (*bake) return cli::bake(bake_args, std::cout);
    if (*render) return cli::render(render_args, std::cout);
    if (*demo) return cli::demo(demo_args, std::cout);
    return report("no command given (see criminowl --help)");
  } catch (const std::bad_alloc&) {
    return report("out of memory (fewer --samples or a smaller input will fit)");
  } catch (const std::exception& e) {
    return report(e.what());
  } catch (...) {
    return report("unexpected non-standard exception");
  }
}
