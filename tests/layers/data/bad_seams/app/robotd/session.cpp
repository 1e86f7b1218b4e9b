// A fixture for check_seams.py.
void place(RobotBackend& b) {
    dynamic_cast<SimBackend&>(b).place(pose);
}
