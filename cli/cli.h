// The `vibrobox` command line (see ../shared/INTERFACE.md): parses arguments, runs the
// subcommand, turns every error into one message on stderr and a non-zero exit code.
#pragma once

namespace app {

int main_cli(int argc, char** argv);

}  // namespace app
