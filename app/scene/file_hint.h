// What to say when a file the user named is not there: "no such file", and the nearest name in
// its folder (the same edit distance as a misspelt key: fig4toml, Fig4.toml -> fig4.toml).
#pragma once

#include <string>

namespace app {

// "scenes/fig4toml: no such file (did you mean scenes/fig4.toml?)"; a folder that is not there
// is named: "run/fig4.toml: no such file (no folder run)".
std::string no_such_file(const std::string& path);

}  // namespace app
