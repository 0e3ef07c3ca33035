// Fuzz target params: the `render --params FILE.json` reader, load_params
// (harness/owl/render_params.hpp), over the paper preset. What it accepts must survive the round
// trip that `demo` saving and `render` loading make: to_json, then apply_json over the defaults,
// gives the same parameters.
//
// Input: the file's bytes, written to a scratch file. Documented errors: ParamsError, naming the
// file.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "harness/owl/render_params.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace criminowl::fuzz {

inline int fuzz_params(const uint8_t* data, size_t size) {
  const std::string path = (scratch_dir() / "params.json").string();
  write_file(path, as_text(data, size));
  try {
    const harness::RenderParams params = harness::load_params(path, harness::preset("paper"));
    const nlohmann::json saved = harness::to_json(params);
    require(harness::to_json(harness::apply_json(harness::RenderParams{}, saved)) == saved,
            "load_params: the parameters do not survive to_json and apply_json");
  } catch (const harness::ParamsError& e) {
    require_names(e.what(), path);
  }
  return 0;
}

}  // namespace criminowl::fuzz
