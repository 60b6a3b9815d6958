lwv_add_plugin(lwv_gesture_arrow SOURCES arrow.cpp)
