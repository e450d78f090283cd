#pragma once

// The commands of the `simox` tool. Adding one: write commands/<name>.cpp defining
// `int run<Name>(int argc, char** argv)`, declare it here and add one line to kCommands in
// main.cpp. argv[0] is the command's name; report errors by throwing (see command_line.hpp).

namespace simox::tool
{

struct Command
{
    const char* name;
    const char* help; ///< one line for `simox --help`
    int (*run)(int argc, char** argv);
};

int runPlugins(int argc, char** argv);
int runConfig(int argc, char** argv);
int runFk(int argc, char** argv);
int runInfo(int argc, char** argv);
int runDemo(int argc, char** argv);
int runMesh(int argc, char** argv);
int runIk(int argc, char** argv);
int runRender(int argc, char** argv);
int runCollide(int argc, char** argv);
int runPlan(int argc, char** argv);
int runGrasp(int argc, char** argv);
int runSimulate(int argc, char** argv);
int runReach(int argc, char** argv);
int runConvert(int argc, char** argv);

} // namespace simox::tool
