// The JSON config reader (generate-dataset --config): the checked parser (core/json_io.h), the
// preset overrides and the range checks of scenes/preset.h.
#include "core/json_io.h"
#include "scenes/preset.h"
#include "tests/fuzz/fuzz_target.h"

FT_FUZZ_TARGET(config_json) {
  const std::string text(ft::fuzz::AsText(data, size));
  ft::fuzz::ExpectRefusal([&] {
    const ft::Json j = ft::ParseJson(text, "fuzz.json");
    ft::scenes::PresetConfig config = ft::scenes::PresetByName("movi-a");
    ft::scenes::ApplyOverrides(j, "fuzz.json", &config);
    ft::scenes::Validate(config, "fuzz.json");
    ft::scenes::ToJson(config).dump();
  });
  ft::fuzz::ExpectRefusal([&] { ft::ParseOrderedJson(text, "fuzz.json").dump(); });
}
