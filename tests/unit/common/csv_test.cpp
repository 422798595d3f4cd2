// Escaping for output files (common/utility/csv.h) and cutting long values out of messages
// (common/utility/errors.h): no string a user controls can add a row, end a field, or fill the
// terminal.
#include <catch2/catch_test_macros.hpp>

#include <string>
#include <vector>

#include "common/utility/csv.h"
#include "common/utility/errors.h"

using namespace swarmanoid;
using namespace std::string_literals;

namespace {

// Every hostile character at once: a newline (a new row), a comma (a new field), a quote, CR,
// a NUL, and a line that would look like an SSH key.
const std::string kNasty = "a,b\"c\nssh-ed25519 AAAA attacker@host\r\n\0end"s;

}  // namespace

TEST_CASE("csv: plain fields are written as they are, others quoted with quotes doubled", "[csv]") {
  CHECK(CsvField("explore") == "explore");
  CHECK(CsvField("") == "");
  CHECK(CsvField("a,b") == "\"a,b\"");
  CHECK(CsvField("say \"hi\"") == "\"say \"\"hi\"\"\"");
  CHECK(CsvField("two\nlines") == "\"two\nlines\"");
  // NUL, which CSV readers refuse, becomes U+FFFD.
  CHECK(CsvField("a\0b"s) == "a\xEF\xBF\xBD" "b");
}

TEST_CASE("csv: a record of hostile fields reads back as the same fields, one record", "[csv]") {
  std::string text = "1";
  for (const std::string& f : {kNasty, std::string("plain"), std::string(",")}) {
    text += ',';
    AppendCsvField(text, f);
  }
  text += "\n2,next\n";
  std::size_t pos = 0;
  std::vector<std::string> fields;
  REQUIRE(ReadCsvRecord(text, pos, fields));
  REQUIRE(fields.size() == 4);
  std::string expected = kNasty;
  expected.replace(expected.find('\0'), 1, "\xEF\xBF\xBD");
  CHECK(fields[1] == expected);
  CHECK(fields[2] == "plain");
  CHECK(fields[3] == ",");
  REQUIRE(ReadCsvRecord(text, pos, fields));
  CHECK(fields == std::vector<std::string>{"2", "next"});
  CHECK_FALSE(ReadCsvRecord(text, pos, fields));
}

TEST_CASE("json: quotes, backslashes, control characters and NULs are escaped; bad UTF-8 replaced", "[csv]") {
  CHECK(JsonEscape("plain") == "plain");
  CHECK(JsonEscape("a\"b\\c") == "a\\\"b\\\\c");
  CHECK(JsonEscape("l1\nl2\r\t") == "l1\\nl2\\r\\t");
  CHECK(JsonEscape("a\0b\x01\x7f"s) == "a\\u0000b\\u0001\\u007f");
  CHECK(JsonEscape("caf\xC3\xA9") == "caf\xC3\xA9");                 // UTF-8 kept
  CHECK(JsonEscape("bad\xFF\xC3") == "bad\xEF\xBF\xBD\xEF\xBF\xBD");  // not UTF-8
  CHECK(JsonEscape("\xED\xA0\x80") == "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // a surrogate
  // No raw control character survives: the line stays one line.
  const std::string escaped = JsonEscape(kNasty);
  for (char c : escaped) CHECK(static_cast<unsigned char>(c) >= 0x20);
}

TEST_CASE("messages: long quoted values are cut, short ones and apostrophes kept", "[csv]") {
  const std::string value(100'000, 'x');
  const std::string cut = CutQuotedValues("t.xml:3: <box> attribute 'size': expected 3 numbers, found \"" + value + "\"");
  CHECK(cut.size() < 400);
  CHECK(cut.find("(100000 characters)") != std::string::npos);
  CHECK(cut.rfind("\"") == cut.size() - 1);
  // Cutting twice changes nothing.
  CHECK(CutQuotedValues(cut) == cut);
  const std::string normal = "robot 'fb0': the controller's Init failed: cannot open \"/tmp/x.csv\"";
  CHECK(CutQuotedValues(normal) == normal);
  // Long element and attribute names too.
  const std::string element = CutQuotedValues("<" + value + ">: unknown element");
  CHECK(element.size() < 300);
  CHECK(element.find("(100000 characters)>") != std::string::npos);
  // An unclosed quote runs to the end: cut as well.
  CHECK(CutQuotedValues("found \"" + value).size() < 300);
}
