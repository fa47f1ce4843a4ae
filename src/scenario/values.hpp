#pragma once
// Scenario values as text: the type names of the XML (`integer`, `boolean`, `string`, `vector`)
// and the `contents` attribute of a constant or variable ("314159", "true", "Display message",
// "(11,22,33)"). Handler-call literals have their own syntax (handler_call.hpp): there a string
// is quoted, here it is the attribute's text as is.
#include <optional>
#include <string>
#include <string_view>

#include "scenario/scenario.hpp"

namespace midas::scenario {

// "integer", "boolean", "string", "vector": the spelling written to XML.
std::string_view type_name(ValueType t);
// Accepts the names above in any letter case (the seed's text also writes INTEGER, BOOLEAN...).
std::optional<ValueType> parse_type_name(std::string_view name);

// The value a variable holds when its declaration gives no contents: 0, false, "", ().
Value default_value(ValueType t);

// Parses `text` as contents of type `t`. On failure returns nothing and sets `why` to what is
// wrong, e.g. "'3.5' is not an INTEGER".
std::optional<Value> parse_contents(std::string_view text, ValueType t, std::string& why);

// The contents text of a value; parse_contents(contents_text(v), type_of(v)) gives v back.
std::string contents_text(const Value& v);

// Shortest decimal text that reads back as the same double ("11", "0.25", "-1e-07").
std::string number_text(double v);

// A vector "(1,2.5,-3)": optional blanks around numbers and commas, "()" is empty.
// Returns the vector, or nothing with `why` set.
std::optional<Vector> parse_vector(std::string_view text, std::string& why);

// A plain decimal number ("2.5", "-1e-3", "7"); no "inf", "nan" or hex forms.
std::optional<double> parse_decimal(std::string_view text);

// A decimal integer with optional sign that fits in 64 bits.
std::optional<std::int64_t> parse_integer(std::string_view text);

// Names of variables, constants, handlers and arguments: a letter or '_' then letters, digits, '_'.
bool is_identifier(std::string_view s);

}  // namespace midas::scenario
