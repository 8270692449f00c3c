#pragma once
// What every subcommand shares: one way to report an error, and one list splitter.

#include <orient/result.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace orient::cli {

/// Prints `where:line:column: error: message` (or `where: error: message` when the error has
/// no line; `orient: error: message` when `where` is empty) on `err`.
void report(std::FILE* err, std::string_view where, const Error& e);
void report(std::FILE* err, std::string_view where, std::string_view message);

/// "no joint called 'NAME' in WHERE", with the closest joint names (`anim::similar_names`:
/// 'mixamorig:Hips' for 'Hips') when there are any.
std::string unknown_joint(std::string_view name, std::string_view where, const std::vector<std::string>& names);

/// The items of a `sep`-separated list ("a,b,c"), empty items included ("a,,b" has three).
std::vector<std::string> split_list(std::string_view text, char sep = ',');

/// Why `output` may not be written over: it is one of `inputs` (the same file, by whatever
/// path), unless `force`. Empty when writing is fine.
std::string refuse_overwrite(const std::string& output, const std::vector<std::string>& inputs, bool force);

/// `relative` to the folder above the running executable's `bin/` (the install or build tree:
/// `share/orient/cmu_walk.bvh`), or to `bin/..` when the executable's path is unknown.
std::filesystem::path beside_executable(std::string_view relative);

}  // namespace orient::cli
