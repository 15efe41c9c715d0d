hes_add_plugin(sim SOURCES SimDevice.cpp)
