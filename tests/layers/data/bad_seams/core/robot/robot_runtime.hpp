#pragma once
// A fixture for check_seams.py: every line below the comments is an offence.
struct RobotRuntime {
    bool markers() const { return modality_ == "markers"; }
};
