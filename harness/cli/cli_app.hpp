// criminowl CLI: the command line's grammar, every command and its options (CLI11), apart from
// what the commands do. main.cpp parses with it and runs the command it names; the fuzz target
// tests/fuzz/cli_fuzz.cpp parses with it and runs nothing.
#pragma once

#include "harness/cli/bake_command.hpp"
#include "harness/cli/commands.hpp"
#include "harness/cli/demo_command.hpp"
#include "harness/cli/figures_command.hpp"
#include "harness/cli/ibl_command.hpp"
#include "harness/cli/mesh_command.hpp"
#include "harness/cli/render_command.hpp"

namespace CLI {
class App;
}

namespace criminowl::cli {

// Every command's arguments, which the options fill as they are parsed.
struct CliArgs {
  EvalArgs eval;
  CheckArgs check;
  IblArgs ibl;
  BakeArgs bake;
  MeshArgs mesh;
  RenderArgs render;
  DemoArgs demo;
  FiguresArgs figures;
};

// The subcommands: after a parse, the one the command line named tests true (`if (*commands.eval)`).
struct CliCommands {
  CLI::App* eval = nullptr;
  CLI::App* check = nullptr;
  CLI::App* info = nullptr;
  CLI::App* ibl = nullptr;
  CLI::App* bake = nullptr;
  CLI::App* mesh = nullptr;
  CLI::App* render = nullptr;
  CLI::App* demo = nullptr;
  CLI::App* figures = nullptr;
};

// Names and describes `app` ("criminowl") and adds every command and its options, bound to `args`
// (which must outlive `app`). app.parse(...) then fills `args`, or throws CLI::ParseError
// (CLI::CallForHelp for --help).
CliCommands build_app(CLI::App& app, CliArgs& args);

}  // namespace criminowl::cli
