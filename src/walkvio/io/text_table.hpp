#pragma once
// Reading delimited text tables (CSV or whitespace separated) line by line, with the file name and
// 1-based line number kept for error messages. Locale independent.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "walkvio/core/time.hpp"

namespace walkvio::io {

/// One data row of a table: its fields and where it came from.
struct TableRow {
  std::size_t line = 0;             ///< 1-based line number in the file
  std::vector<std::string> fields;  ///< trimmed fields
};

/// Field separators accepted by readTable.
enum class Separator { kComma, kWhitespace, kCommaOrWhitespace };

/// Reads every non-empty line that does not start with '#'. Throws ParseError naming the file if it
/// cannot be opened. Empty fields between commas are kept (and rejected later by the parsers).
std::vector<TableRow> readTable(const std::string& path, Separator separator);

/// The first line of the file if it is a '#' comment (a header), without the '#'; else empty.
std::string readHeaderComment(const std::string& path);

/// Field parsers: throw ParseError(file, line, "column <c> ('<text>'): ...") on anything that is
/// not a complete finite number. `column` is 1-based.
double parseDouble(const std::string& field, const std::string& file, std::size_t line,
                   std::size_t column);
std::int64_t parseInt64(const std::string& field, const std::string& file, std::size_t line,
                        std::size_t column);
TimeNs parseSecondsField(const std::string& field, const std::string& file, std::size_t line,
                         std::size_t column);

/// True for the spellings of NaN and Inf a CSV writer produces ("nan", "-nan", "nan(0x1)", "inf",
/// "-Inf", "+infinity", ... in any case): such a row is skipped by the readers, not an error.
bool isNonFiniteText(std::string_view field);

/// Throws ParseError unless row has exactly `expected` fields.
void requireColumns(const TableRow& row, std::size_t expected, const std::string& file);

/// A recording cut off mid-line (often without the final newline) leaves a last row with fewer
/// than `expected` fields, or with an empty last field when the cut fell just after a comma. Such a
/// LAST row is dropped with a warning naming the file and line, and true is returned; an
/// incomplete row anywhere else is left to requireColumns (a corrupt file is an error).
bool dropIncompleteLastRow(std::vector<TableRow>& rows, std::size_t expected,
                           const std::string& file);

}  // namespace walkvio::io
