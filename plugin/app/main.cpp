#include "plugin/app/cli.h"

int main(int argc, char** argv) { return ft::RunCli(argc, argv); }
