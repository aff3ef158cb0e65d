/// @file
/// The tune descriptor's reference (docs/descriptor.md, "The tune descriptor"), generated from
/// the tables the reader validates with (tune.hpp: the key lists, the names of every choice, the
/// budget's bound, the name rule; suite::summary_metrics), so it cannot drift from the parser.
/// Here, not beside io::descriptor_reference: io is below the tune layer and cannot see it.
#pragma once

#include <string>
#include <vector>

namespace sgfpt::tune {

/// The section "## The tune descriptor" in Markdown: every key with its type, default, allowed
/// values and meaning.
std::string tune_reference();

/// What `sgfpt schema` prints and docs/descriptor.md holds: io::descriptor_reference() followed
/// by tune_reference().
std::string schema_reference();

/// Keys the reader accepts (tune_key_lists) that the reference does not describe, and described
/// keys it does not accept. Empty when the two agree.
std::vector<std::string> undocumented_tune_keys();

}  // namespace sgfpt::tune
