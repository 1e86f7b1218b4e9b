// A fixture for check_seams.py.
void run(RobotRuntime& rt) {
    auto* topo = dynamic_cast<TopoModality*>(rt.findModality("topo"));
    events.push_back(protocol::LearnEvent{"junction", fields});
}
