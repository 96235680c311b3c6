// The `pelorus` command line: run, validate, plugins, export, plus the
// subcommands that plugins provide (radar-info, track-eval, eval, ...).
#pragma once

namespace pelorus::host {
int main(int argc, char** argv);
}
