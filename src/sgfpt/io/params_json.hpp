// The JSON side of a kind's parameter schema (sgfpt/params.hpp): one reader and one writer for
// the Params of every plant and law.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <sgfpt/io/descriptor_reader.hpp>
#include <sgfpt/params.hpp>

namespace sgfpt::io::detail {

// The keys the parameters declare, in declaration order.
std::vector<std::string> param_keys(AnyParams p);

// Checks the keys of `o` (the parameters' keys plus `extra`; `owner` names the kind in
// messages) and overwrites each parameter given there with its valid value.
void read_params(const Object& o, AnyParams& p, std::span<const std::string_view> extra,
                 std::string_view owner);

// Reads the fields of `p` from `o` without checking keys (the caller does).
void read_fields(const Object& o, AnyParams& p);

// Writes every parameter into `out` (an object).
void write_params(AnyParams p, nlohmann::json& out);

}  // namespace sgfpt::io::detail
