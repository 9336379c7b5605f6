#include "common/experiments/json_writer.hpp"

#include <cmath>
#include <cstdio>

#include "common/core/number_text.hpp"

namespace lamas {

std::string JsonEscape(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string JsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  return ShortestText(value);
}

std::string JsonNumber(double value, int significant) {
  if (!std::isfinite(value)) return "null";
  return RoundedText(value, significant);
}

namespace {

// Copies `json`'s strings verbatim and hands every other character to
// `outside(c, i, out)`, which writes what it becomes.
template <class Outside>
std::string OutsideStrings(const std::string& json, Outside outside) {
  std::string out;
  bool in_string = false;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < json.size()) {
        out += json[++i];
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
      out += c;
    } else {
      outside(c, i, out);
    }
  }
  return out;
}

}  // namespace

std::string IndentJson(const std::string& json) {
  int depth = 0;
  return OutsideStrings(json, [&](char c, std::size_t i, std::string& out) {
    const auto newline = [&] {
      out += '\n';
      out.append(2 * static_cast<std::size_t>(depth), ' ');
    };
    switch (c) {
      case '{':
      case '[':
        out += c;
        if (i + 1 < json.size() && (json[i + 1] == '}' || json[i + 1] == ']')) break;
        ++depth;
        newline();
        break;
      case '}':
      case ']':
        if (i > 0 && json[i - 1] != '{' && json[i - 1] != '[') {
          --depth;
          newline();
        }
        out += c;
        break;
      case ',': out += c; newline(); break;
      case ':': out += ": "; break;
      default: out += c;
    }
  });
}

std::string CompactJson(const std::string& json) {
  return OutsideStrings(json, [](char c, std::size_t, std::string& out) {
    if (c != ' ' && c != '\n' && c != '\t' && c != '\r') out += c;
  });
}

void JsonWriter::separator() {
  if (first_.empty()) return;
  if (!first_.back()) out_ += ",";
  first_.back() = false;
}

void JsonWriter::write_key(const std::string& k) {
  separator();
  out_ += JsonEscape(k) + ":";
}

JsonWriter& JsonWriter::begin_object() {
  separator();
  out_ += "{";
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::end_object() {
  out_ += "}";
  first_.pop_back();
  return *this;
}

JsonWriter& JsonWriter::begin_array(const std::string& k) {
  write_key(k);
  out_ += "[";
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::end_array() {
  out_ += "]";
  first_.pop_back();
  return *this;
}

JsonWriter& JsonWriter::begin_object(const std::string& k) {
  write_key(k);
  out_ += "{";
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::field(const std::string& k, const std::string& v) {
  write_key(k);
  out_ += JsonEscape(v);
  return *this;
}

JsonWriter& JsonWriter::field(const std::string& k, double v) {
  write_key(k);
  out_ += JsonNumber(v);
  return *this;
}

JsonWriter& JsonWriter::field(const std::string& k, double v, int significant) {
  write_key(k);
  out_ += JsonNumber(v, significant);
  return *this;
}

JsonWriter& JsonWriter::field(const std::string& k, std::int64_t v) {
  write_key(k);
  out_ += std::to_string(v);
  return *this;
}

JsonWriter& JsonWriter::field(const std::string& k, bool v) {
  write_key(k);
  out_ += v ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::null_field(const std::string& k) {
  write_key(k);
  out_ += "null";
  return *this;
}

JsonWriter& JsonWriter::value(double v) {
  separator();
  out_ += JsonNumber(v);
  return *this;
}

JsonWriter& JsonWriter::value(const std::string& v) {
  separator();
  out_ += JsonEscape(v);
  return *this;
}

JsonWriter& JsonWriter::raw_field(const std::string& k, const std::string& json) {
  write_key(k);
  out_ += json;
  return *this;
}

}  // namespace lamas
