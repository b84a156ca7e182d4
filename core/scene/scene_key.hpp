#pragma once
// The keys a scene may hold, as the loader reads them (scene_keys(), core/io/scene_io.hpp; collected by
// core/scene/table_reader.hpp's listing mode): what docs/scenes.md's key table is tested against.
#include <string>
#include <vector>

namespace vgas {

struct SceneKey {
  std::string key;       // "section.key" or "section.table.key"; a table's own path for a sub-table
  std::string kind;      // "number", "integer", "word", "words", "boolean", "table"
  std::string fallback;  // the default the loader applies ("" for an optional key without one)
  std::string allowed;   // the allowed values as the loader's errors word them
};

// The keys met by TableReaders in listing mode, each once, in reading order.
struct KeyListing {
  std::vector<SceneKey> keys;
  void note(SceneKey key);
};

}  // namespace vgas
