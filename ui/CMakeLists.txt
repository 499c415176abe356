# gyroprint_ui: Qt6 widgets and the VTK bridge (filled by the desktop-application issue).
