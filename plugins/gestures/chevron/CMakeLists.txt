lwv_add_plugin(lwv_gesture_drill_down SOURCES drill_down.cpp)
lwv_add_plugin(lwv_gesture_roll_up SOURCES roll_up.cpp)
