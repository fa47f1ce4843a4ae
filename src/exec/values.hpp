#pragma once
// How the executor names and prints the scenario's typed values: in diagnostics, in the progress
// output and in the JSON Lines trace.
#include <string>
#include <string_view>

#include "scenario/scenario.hpp"

namespace midas::exec {

using scenario::Value;
using scenario::ValueType;
using scenario::Vector;

// "INTEGER", "BOOLEAN", "STRING", "VECTOR": the spelling of the ISEN XML.
std::string_view type_label(ValueType t);

// A value as a scenario author would write it: 42, true, "text", (1,2,3).
std::string value_text(const Value& v);

// Appends `text` as a JSON string literal (quotes and escapes included).
void append_json_string(std::string& out, std::string_view text);

// Appends a value as JSON: a number, true/false, a string, or an array of numbers.
void append_json_value(std::string& out, const Value& v);

// Appends a number the shortest way that reads back to the same double ("0.12", "3", "1e+300").
void append_json_number(std::string& out, double x);

}  // namespace midas::exec
