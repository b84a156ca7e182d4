#include "core/scene/table_reader.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/scene/errors.hpp"

namespace vgas {

namespace {
std::string quoted_list(const std::vector<std::string>& words) {
  std::string list;
  for (auto& a : words) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  return list;
}
}  // namespace

void KeyListing::note(SceneKey key) {
  for (const SceneKey& k : keys)
    if (k.key == key.key) return;
  keys.push_back(std::move(key));
}

void TableReader::note(const std::string& key, const char* kind, std::string fallback, std::string allowed) {
  if (listing_) listing_->note({child(key), kind, std::move(fallback), std::move(allowed)});
}

double TableReader::number(const std::string& key, double fallback, double lo, double hi, bool lo_open, bool hi_open,
                           const std::string& range_text) {
  note(key, "number", fmt::format("{:g}", fallback), range_text);
  const toml::node* node = take(key);
  if (!node) return fallback;
  double v;
  if (auto i = node->as_integer()) v = static_cast<double>(i->get());
  else if (auto f = node->as_floating_point()) v = f->get();
  else fail(key, node, "must be a number; allowed: " + range_text);
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  if (!ok) fail(key, node, fmt::format("{} is out of range; allowed: {}", v, range_text));
  return v;
}

std::optional<double> TableReader::optional_number(const std::string& key, double lo, double hi, bool lo_open,
                                                  bool hi_open, const std::string& range_text) {
  note(key, "number", "", range_text);
  if (!has(key)) {
    used_.insert(key);
    return std::nullopt;
  }
  return number(key, 0.0, lo, hi, lo_open, hi_open, range_text);
}

int TableReader::integer(const std::string& key, int fallback, long long lo, long long hi) {
  const std::string range = fmt::format("an integer in [{}, {}]", lo, hi);
  note(key, "integer", std::to_string(fallback), range);
  const toml::node* node = take(key);
  if (!node) return fallback;
  auto i = node->as_integer();
  if (!i) {
    // A whole number too large for TOML's integers (1e20, or 99999999999999999999 read as a word)
    // is out of range, not "not an integer" (issue 29).
    double v = std::nan("");
    if (auto f = node->as_floating_point()) v = f->get();
    if (auto s = node->as_string()) try {
        std::size_t used = 0;
        v = std::stod(s->get(), &used);
        if (used != s->get().size() || s->get().find_first_not_of("+-0123456789") != std::string::npos) v = std::nan("");
      } catch (const std::exception&) {
        v = s->get().find_first_not_of("+-0123456789") == std::string::npos && !s->get().empty() ? HUGE_VAL : std::nan("");
      }
    if (std::isinf(v) || (std::isfinite(v) && v == std::floor(v) && (v < double(lo) || v > double(hi))))
      fail(key, node, fmt::format("{} is out of range; allowed: {}", v, range));
    fail(key, node, "must be an integer; allowed: " + range);
  }
  if (i->get() < lo || i->get() > hi) fail(key, node, fmt::format("{} is out of range; allowed: {}", i->get(), range));
  return static_cast<int>(i->get());
}

std::string TableReader::word(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed) {
  const std::string list = quoted_list(allowed);
  note(key, "word", fallback, list);
  const toml::node* node = take(key);
  if (!node) return fallback;
  auto s = node->as_string();
  if (!s) fail(key, node, "must be a string; allowed: " + list);
  for (auto& a : allowed)
    if (s->get() == a) return a;
  fail(key, node, fmt::format("\"{}\" is not allowed; allowed: {}", s->get(), list));
}

std::vector<std::string> TableReader::words(const std::string& key, const std::vector<std::string>& fallback,
                                            const std::vector<std::string>& allowed) {
  const std::string list = quoted_list(allowed);
  note(key, "words", fmt::format("{}", fmt::join(fallback, ", ")), list + ", or an array of them");
  const toml::node* node = take(key);
  if (!node) return fallback;
  std::vector<const toml::node*> items;
  if (auto arr = node->as_array())
    for (auto& item : *arr) items.push_back(&item);
  else
    items.push_back(node);
  if (items.empty()) fail(key, node, "must name at least one; allowed: " + list);
  std::vector<std::string> out;
  for (const toml::node* item : items) {
    auto s = item->as_string();
    if (!s) fail(key, node, "must be a string or an array of strings; allowed: " + list);
    if (std::find(allowed.begin(), allowed.end(), s->get()) == allowed.end())
      fail(key, node, fmt::format("\"{}\" is not allowed; allowed: {}", s->get(), list));
    if (std::find(out.begin(), out.end(), s->get()) != out.end())
      fail(key, node, fmt::format("\"{}\" is named twice; allowed: each of {} at most once", s->get(), list));
    out.push_back(s->get());
  }
  return out;
}

bool TableReader::boolean(const std::string& key, bool fallback) {
  note(key, "boolean", fallback ? "true" : "false", "true or false");
  const toml::node* node = take(key);
  if (!node) return fallback;
  auto b = node->as_boolean();
  if (!b) fail(key, node, "must be true or false");
  return b->get();
}

std::optional<TableReader> TableReader::sub(const std::string& key) {
  if (listing_) {
    note(key, "table", "", "a table, or true for its defaults");
    used_.insert(key);
    return TableReader(*listing_, child(key), file_);
  }
  const toml::node* node = take(key);
  if (!node) return std::nullopt;
  if (auto b = node->as_boolean()) {
    if (b->get()) return TableReader(nullptr, child(key), file_);
    return std::nullopt;
  }
  auto t = node->as_table();
  if (!t) fail(key, node, "must be a table such as { bins = 60 }, or true for the defaults");
  return TableReader(t, child(key), file_);
}

void TableReader::reject_unknown(const std::vector<std::string>& known_for_message) {
  // Listing mode: a key the reader accepts without a call above (none today) still gets its row.
  for (const auto& k : known_for_message) note(k, "", "", "");
  if (!table_) return;
  for (auto&& [k, node] : *table_) {
    const std::string key(k.str());
    if (!used_.count(key)) {
      std::string list;
      for (auto& a : known_for_message) list += (list.empty() ? "" : ", ") + a;
      fail(key, &node, "unknown key; allowed keys here: " + list);
    }
  }
}

void TableReader::fail(const std::string& key, const toml::node* node, const std::string& why) const {
  if (!node && table_) node = table_->get(key);  // cross-key checks: still point at the key's line
  const int line = node ? static_cast<int>(node->source().begin.line) : 0;
  throw InputError(file_, child(key), why, line);
}

const toml::node* TableReader::take(const std::string& key) {
  used_.insert(key);
  return table_ ? table_->get(key) : nullptr;
}

}  // namespace vgas
