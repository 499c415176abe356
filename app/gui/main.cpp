// gyroprint: the desktop application (everything lives in gyroprint_ui).
#include "app/gui_app.hpp"

int main(int argc, char** argv) { return gp::ui::guiMain(argc, argv); }
