#pragma once
// The whole `gyroprint` program behind app/gui/main.cpp: command line, --demo, --screenshot.
namespace gp::ui {
int guiMain(int argc, char** argv);
}
