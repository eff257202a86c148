#pragma once
// Application profiles: named DeadReckoningParams sets (the article found that the same
// parameters fail on another floor). Stored as plain "key = value" text, one per line, '#' starts
// a comment. Parsing rejects unknown keys, duplicate keys and bad values with the line number.
//
//   name = lab floor
//   description = the article's swivel chair on a hard laboratory floor
//   zupt_mode = kinematic_rules
//   acc_unchanged_duration_s = 0.5
//
// Keys not in the file keep their DeadReckoningParams defaults.
#include <string>
#include <string_view>
#include <vector>

#include "core/dr/dead_reckoning_params.hpp"

namespace sins::dr {

struct DeadReckoningProfile {
  std::string name;         ///< e.g. "lab floor"
  std::string description;  ///< one line, free text
  DeadReckoningParams params;
};

struct ProfileResult {
  bool ok = false;
  std::string error;  ///< "line 7: unknown key 'foo'" when !ok
  DeadReckoningProfile profile;
};

/// Parses profile text; `source` names the text in error messages (e.g. the file path).
ProfileResult parseProfile(std::string_view text, std::string_view source = "profile");
/// Writes every key (documented with its unit) so the file is a complete, editable record.
std::string formatProfile(const DeadReckoningProfile& profile);

ProfileResult loadProfileFile(const std::string& path);
// No saveProfileFile here: files are written only through io::OutputFile (io/file), which
// formatProfile's text goes to.

/// Built-in profiles: "lab floor", "carpet", "cart", "foot-mounted".
std::vector<DeadReckoningProfile> builtinProfiles();
/// The built-in profile of that name; ok == false (with the list of names) if unknown.
ProfileResult builtinProfile(std::string_view name);

/// Same numbers/choices in every field (used by round-trip tests and the GUI's "modified" mark).
bool sameParams(const DeadReckoningParams& a, const DeadReckoningParams& b);

}  // namespace sins::dr
