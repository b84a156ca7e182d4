#pragma once
// Reading one table of a scene file (toml++) with the error wording of every scene key: the file,
// the line, the key ("section.key") and the allowed range (docs/errors.md). Used by core/io/scene_io
// for the shared sections and by each level for its own section (<level>/settings.cpp).
#include <optional>
#include <set>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "core/scene/scene_key.hpp"

namespace vgas {

// Remembers which keys were read, so that unknown keys can be refused naming the known ones.
class TableReader {
 public:
  // `table` null: an absent section, every key its default. `path` is the section's name ("" for
  // the top level); `file` names the source in errors and must outlive the reader.
  TableReader(const toml::table* table, std::string path, const std::string& file)
      : table_(table), path_(std::move(path)), file_(file) {}
  // Listing mode: no table; every reader call notes its key, default and range in `listing` and
  // returns the default, and every sub-table is entered (scene_keys()).
  TableReader(KeyListing& listing, std::string path, const std::string& file)
      : table_(nullptr), path_(std::move(path)), file_(file), listing_(&listing) {}
  bool listing() const { return listing_ != nullptr; }

  bool has(const std::string& key) const { return table_ && table_->contains(key); }

  // A number in the range lo..hi (open or closed at each end), `range_text` its wording in errors.
  double number(const std::string& key, double fallback, double lo, double hi, bool lo_open, bool hi_open,
                const std::string& range_text);
  // The same for a key without a default: nothing when absent.
  std::optional<double> optional_number(const std::string& key, double lo, double hi, bool lo_open, bool hi_open,
                                        const std::string& range_text);
  int integer(const std::string& key, int fallback, long long lo, long long hi);
  // One of the `allowed` words.
  std::string word(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed);
  // One allowed word or an array of them ("P" or ["P", "N_c"]); no word twice, at least one.
  std::vector<std::string> words(const std::string& key, const std::vector<std::string>& fallback,
                                 const std::vector<std::string>& allowed);
  bool boolean(const std::string& key, bool fallback);
  // A sub-table (inline or not); `true` also switches on a sub-table with default values.
  std::optional<TableReader> sub(const std::string& key);
  // InputError for the first key not read so far, listing `known_for_message`.
  void reject_unknown(const std::vector<std::string>& known_for_message);
  [[noreturn]] void fail(const std::string& key, const toml::node* node, const std::string& why) const;

  const std::string& path() const { return path_; }
  std::string child(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  const toml::node* take(const std::string& key);
  void note(const std::string& key, const char* kind, std::string fallback, std::string allowed);
  const toml::table* table_;
  std::string path_;
  const std::string& file_;
  std::set<std::string> used_;
  KeyListing* listing_ = nullptr;
};

}  // namespace vgas
