// criminowl: the command line. Parses the arguments (CLI11, the grammar in cli_app.cpp) and runs one
// command from commands.cpp.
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

#include "harness/cli/cli_app.hpp"
#include "harness/io/interrupt_cleanup.hpp"

namespace cli = criminowl::cli;

namespace {

int report(const std::string& message) {
  std::cerr << "criminowl: error: " << message << '\n';
  return cli::exit_error;
}

}  // namespace

int main(int argc, char** argv) {
  // SIGINT and SIGTERM take every unfinished output file's temporary with them.
  criminowl::harness::install_interrupt_cleanup();
  CLI::App app;
  cli::CliArgs args;
  const cli::CliCommands commands = cli::build_app(app, args);
  cli::EvalArgs& eval_args = args.eval;
  cli::CheckArgs& check_args = args.check;

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help
    return report(std::string(e.what()) + " (see criminowl --help)");
  }

  try {
    if (*commands.eval && !eval_args.list && !eval_args.source.function.empty()) {
      if (!eval_args.function.empty() && eval_args.function != eval_args.source.function)
        return report("two function names: " + eval_args.function + " and --function " + eval_args.source.function);
      eval_args.function = eval_args.source.function;
    }
    if (*commands.eval) return eval_args.list ? cli::list_functions(std::cout) : cli::eval(eval_args);
    if (*commands.check && check_args.source.file.empty() && !check_args.source.function.empty()) {
      check_args.functions.push_back(check_args.source.function);  // --function NAME names a library function
      check_args.source.function.clear();
    }
    if (*commands.check) return cli::check(check_args, std::cout);
    if (*commands.info) return cli::info(std::cout);
    if (*commands.ibl) return cli::ibl(args.ibl, std::cout);
    if (*commands.mesh) return cli::mesh(args.mesh, std::cout);
    if (*commands.bake) return cli::bake(args.bake, std::cout);
    if (*commands.render) return cli::render(args.render, std::cout);
    if (*commands.demo) return cli::demo(args.demo, std::cout);
    if (*commands.figures) return cli::figures(args.figures, std::cout);
    return report("no command given (see criminowl --help)");
  } catch (const std::bad_alloc&) {
    return report("out of memory (fewer --samples or a smaller input will fit)");
  } catch (const std::exception& e) {
    return report(e.what());
  } catch (...) {
    return report("unexpected non-standard exception");
  }
}
