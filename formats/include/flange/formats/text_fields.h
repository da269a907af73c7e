// Small helpers shared by the text readers: splitting a line into fields
// and parsing numbers strictly (the whole field must be a finite number).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace flange {

// Splits on spaces, tabs, commas and semicolons; empty fields are dropped.
std::vector<std::string_view> SplitFields(std::string_view line);

// The whole field as a double, or nullopt (text, empty, trailing garbage).
// NaN and infinities parse as numbers; callers reject them where needed.
std::optional<double> ParseNumber(std::string_view field);

// Trims ASCII white space (and a trailing '\r') from both ends.
std::string_view Trim(std::string_view s);

// Splits text into lines (handles \n and \r\n).
std::vector<std::string_view> SplitLines(std::string_view text);

// Lower-case copy.
std::string ToLower(std::string_view s);

// A number for messages and headers: printf %.<significant>g.
std::string FormatNumber(double v, int significant = 6);
// A number with `decimals` decimals (printf %.<decimals>f), never "-0.000".
std::string FormatFixed(double v, int decimals);

// The closest of `candidates` to `word` for a "did you mean" (a misspelt
// option, command or key): within an edit distance of a third of its
// length (at least 1, at most 3), a swap of neighbours counting one; ""
// if none is that close.
std::string ClosestWord(const std::string& word, const std::vector<std::string>& candidates);

// The shortest text that reads back as the same double ("0.1", "0.30000000000000004").
std::string ShortestNumber(double v);

}  // namespace flange
