#pragma once

#include <string>
#include <vector>

namespace srps::app {

// The message for a first word that names no subcommand: the word, the nearest name when it is
// close (at most a third of its letters, and at least one, edited), and every subcommand's name:
// "unknown command 'plna'; did you mean 'plan'? The commands are: ...".
std::string unknownCommandMessage(const std::string& word, const std::vector<std::string>& names);

}  // namespace srps::app
