#pragma once
/// CSV field quoting (RFC 4180): the one rule every CSV writer of railfreq uses.
#include <string>
#include <string_view>

namespace railfreq::core {

/// `text` as one CSV field: unchanged unless it holds a comma, a double quote, CR or LF;
/// then enclosed in double quotes with every double quote doubled.
std::string CsvField(std::string_view text);

}  // namespace railfreq::core
