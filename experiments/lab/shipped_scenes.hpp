#pragma once
// The shipped scenes (experiments/scenes/*.toml), compiled into the lab so
// the page needs no file: embed_scenes.cmake writes shipped_scenes.cpp.

#include <string_view>
#include <vector>

namespace stepwise::lab {

struct ShippedScene {
  std::string_view name;  // the file name without .toml
  std::string_view text;
};
const std::vector<ShippedScene>& shipped_scenes();

}  // namespace stepwise::lab
