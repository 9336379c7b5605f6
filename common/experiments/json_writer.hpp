// File: json_writer.hpp
// A small streaming JSON writer for summaries and --json output: keys in insertion
// order, doubles printed as their shortest round-trip text (a parameter reads
// as given: 0.05, not 0.050000000000000003) or, for measured figures, to a
// given number of significant digits; NaN and infinities as null.
// IndentJson lays a compact object out one key per line (summary.json).
//
// Example:
//   JsonWriter json;
//   json.begin_object().field("runs", 200).field("table_sha256", hash).end_object();
//   std::string text = json.str();
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lamas {

// Measured rates and times keep this many significant digits in every summary.
inline constexpr int kMeasuredDigits = 4;

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array(const std::string& key);
  JsonWriter& end_array();
  JsonWriter& begin_object(const std::string& key);
  JsonWriter& field(const std::string& key, const std::string& value);
  JsonWriter& field(const std::string& key, const char* value) { return field(key, std::string(value)); }
  JsonWriter& field(const std::string& key, double value);
  // A measured figure: `significant` digits.
  JsonWriter& field(const std::string& key, double value, int significant);
  JsonWriter& field(const std::string& key, std::int64_t value);
  JsonWriter& field(const std::string& key, int value) { return field(key, static_cast<std::int64_t>(value)); }
  JsonWriter& field(const std::string& key, bool value);
  JsonWriter& null_field(const std::string& key);
  JsonWriter& value(double v);
  JsonWriter& value(const std::string& v);
  // Inserts already-serialised JSON as the value of `key`.
  JsonWriter& raw_field(const std::string& key, const std::string& json);

  const std::string& str() const { return out_; }

 private:
  void separator();
  void write_key(const std::string& key);

  std::string out_;
  std::vector<bool> first_;  // per open container: nothing written yet
};

std::string JsonEscape(const std::string& text);
std::string JsonNumber(double value);
std::string JsonNumber(double value, int significant);

// `json` (compact, as JsonWriter writes it) indented by two spaces per level.
std::string IndentJson(const std::string& json);
// `json` without whitespace outside strings.
std::string CompactJson(const std::string& json);

}  // namespace lamas
