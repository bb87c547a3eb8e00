#include "walkvio/io/text_table.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>

#include "walkvio/core/errors.hpp"
#include "walkvio/core/log.hpp"

namespace walkvio::io {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::string trim(std::string_view s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && isSpace(s[b])) ++b;
  while (e > b && isSpace(s[e - 1])) --e;
  return std::string(s.substr(b, e - b));
}

std::vector<std::string> splitComma(std::string_view line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

std::vector<std::string> splitWhitespace(std::string_view line, bool commas_too) {
  std::vector<std::string> fields;
  std::size_t i = 0;
  const auto is_sep = [&](char c) { return isSpace(c) || (commas_too && c == ','); };
  while (i < line.size()) {
    while (i < line.size() && is_sep(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_sep(line[i])) ++i;
    if (i > start) fields.emplace_back(line.substr(start, i - start));
  }
  return fields;
}

std::string describe(std::size_t column, const std::string& field) {
  return "column " + std::to_string(column) + " ('" + field + "')";
}

}  // namespace

std::vector<TableRow> readTable(const std::string& path, Separator separator) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, "cannot open file");
  std::vector<TableRow> rows;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string trimmed = trim(line);
    if (trimmed.empty() || trimmed.front() == '#') continue;
    TableRow row;
    row.line = number;
    switch (separator) {
      case Separator::kComma:
        row.fields = splitComma(trimmed);
        break;
      case Separator::kWhitespace:
        row.fields = splitWhitespace(trimmed, false);
        break;
      case Separator::kCommaOrWhitespace:
        row.fields = splitWhitespace(trimmed, true);
        break;
    }
    rows.push_back(std::move(row));
  }
  if (in.bad()) throw ParseError(path, number, "read error");
  return rows;
}

std::string readHeaderComment(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, "cannot open file");
  std::string line;
  if (!std::getline(in, line)) return {};
  const std::string trimmed = trim(line);
  if (trimmed.empty() || trimmed.front() != '#') return {};
  return trim(std::string_view(trimmed).substr(1));
}

double parseDouble(const std::string& field, const std::string& file, std::size_t line,
                   std::size_t column) {
  double value = 0.0;
  const char* begin = field.data();
  const char* end = field.data() + field.size();
  if (begin != end && *begin == '+') ++begin;  // from_chars rejects a leading '+'
  const auto result = std::from_chars(begin, end, value);
  if (result.ec == std::errc::result_out_of_range && result.ptr == end) {
    throw ParseError(file, line, describe(column, field) + " is out of range");
  }
  if (field.empty() || result.ec != std::errc() || result.ptr != end) {
    throw ParseError(file, line, describe(column, field) + " is not a number");
  }
  if (!std::isfinite(value)) {
    throw ParseError(file, line, describe(column, field) + " is not finite");
  }
  return value;
}

std::int64_t parseInt64(const std::string& field, const std::string& file, std::size_t line,
                        std::size_t column) {
  std::int64_t value = 0;
  const char* end = field.data() + field.size();
  const auto result = std::from_chars(field.data(), end, value);
  if (field.empty() || result.ec != std::errc() || result.ptr != end) {
    throw ParseError(file, line, describe(column, field) + " is not an integer");
  }
  return value;
}

TimeNs parseSecondsField(const std::string& field, const std::string& file, std::size_t line,
                         std::size_t column) {
  const auto t_ns = parseSecondsToNs(field);
  if (!t_ns) {
    throw ParseError(file, line, describe(column, field) + " is not a time in seconds");
  }
  return *t_ns;
}

bool isNonFiniteText(std::string_view field) {
  std::string lower(field);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!lower.empty() && (lower.front() == '+' || lower.front() == '-')) lower.erase(0, 1);
  return lower.rfind("nan", 0) == 0 || lower == "inf" || lower == "infinity";
}

void requireColumns(const TableRow& row, std::size_t expected, const std::string& file) {
  if (row.fields.size() != expected) {
    throw ParseError(file, row.line,
                     "expected " + std::to_string(expected) + " columns, found " +
                         std::to_string(row.fields.size()));
  }
}

bool dropIncompleteLastRow(std::vector<TableRow>& rows, std::size_t expected,
                           const std::string& file) {
  if (rows.empty()) return false;
  const TableRow& last = rows.back();
  const std::size_t n = last.fields.size();
  const bool cut = n < expected || (n == expected && n > 0 && last.fields.back().empty());
  if (!cut) return false;
  log::warn("{}:{}: incomplete last row ({} of {} columns; the recording was cut off), row dropped",
            file, last.line, n == expected ? n - 1 : n, expected);
  rows.pop_back();
  return true;
}

}  // namespace walkvio::io
