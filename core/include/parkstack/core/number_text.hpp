#pragma once
// Numbers as text that reads back as the same double: every file a run writes
// (trace.csv, a plan CSV, summaries) goes through it, so that a trace of a TPCAP
// case near 4.5e9 m can be replayed and checked by someone else to the bit.
#include <optional>
#include <string>

namespace parkstack::core {

/// The shortest decimal text that std::strtod (or std::stod) reads back as
/// exactly `v` (std::to_chars' round-trip form): "0.1", "4484378811.123457",
/// "1e-09"; "1" and "-1" for whole numbers; "-0" keeps the sign of zero;
/// "nan", "inf" and "-inf" for the non-finite values.
std::string exact_text(double v);

/// The whole text (leading blanks allowed, as std::stod) as a finite number;
/// nullopt for anything else: "", "1x", "nan", "inf", "1e999".
std::optional<double> finite_number(const std::string& text);

}  // namespace parkstack::core
