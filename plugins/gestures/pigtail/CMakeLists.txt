lwv_add_plugin(lwv_gesture_pigtail SOURCES pigtail.cpp)
