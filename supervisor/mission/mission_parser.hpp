#pragma once
// Reads and validates a mission file (format: supervisor/missions/README.md).
// Everything that can be checked without starting anything is checked here:
// a wrong file is refused with a MissionError "file:line:column: what",
// before any process starts.
#include <string>

#include "mission/mission.hpp"

namespace hibre::mission {

Mission parse_mission_file(const std::string& path);
// `file` names the text in messages (and gives the default mission name).
Mission parse_mission_text(const std::string& yaml, const std::string& file);

// MISSION as the CLI takes it: an existing file, or a name under
// `missions_dir` ("drive-square" -> missions_dir/drive-square.yaml).
// Throws MissionError listing the missions available.
std::string find_mission(const std::string& name_or_path, const std::string& missions_dir);

// The world file: a name ("empty-room") is worlds_dir/empty-room.yaml; a
// path (with a '/' or ending in .yaml) is taken relative to `base_dir` (the
// mission file's folder for a world written in a mission, the current folder
// for one given on the command line). Throws MissionError at `where` when the
// file does not exist.
std::string resolve_world(const std::string& world, const std::string& worlds_dir,
                          const std::string& base_dir, const SourceLocation& where);
// The mission's own world, relative to the mission file.
std::string resolve_world(const Mission& mission, const std::string& worlds_dir);

}  // namespace hibre::mission
