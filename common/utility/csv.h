#pragma once
// Text that goes into output files, escaped so that no string a user controls (an FSM state
// name, a transition label, an id, an error message) can end a field, a line or a record early.
//
//   CSV    RFC 4180: a field holding a comma, a double quote, CR or LF is written in double
//          quotes with its quotes doubled; other fields as they are. NUL bytes, which CSV
//          readers refuse, become U+FFFD.
//   JSON   the inside of a JSON string: '"' and '\' escaped, control characters as \n, \t,
//          \u0000..., bytes that are not UTF-8 replaced by U+FFFD (JSON text is UTF-8).
#include <string>
#include <string_view>
#include <vector>

namespace swarmanoid {

void AppendCsvField(std::string& out, std::string_view field);
std::string CsvField(std::string_view field);

// Splits one CSV record (as AppendCsvField writes them) into its fields. `text` is read from
// `pos`, which moves past the record's line end; false at the end of the text or when a quoted
// field is not closed.
bool ReadCsvRecord(std::string_view text, std::size_t& pos, std::vector<std::string>& fields);

void AppendJsonEscaped(std::string& out, std::string_view text);
std::string JsonEscape(std::string_view text);

}  // namespace swarmanoid
