#pragma once
// JSON output of every subcommand: text from a file (a joint name, a row that did not parse) may
// hold bytes that are not UTF-8, which JSON cannot carry; they are written as U+FFFD instead of
// stopping the tool (nlohmann's dump throws on them by default; the row fuzzer found it).
#include <nlohmann/json.hpp>

#include <string>

namespace orient::cli {

template <class Json>
std::string json_text(const Json& j, int indent = -1) {
    return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace orient::cli
