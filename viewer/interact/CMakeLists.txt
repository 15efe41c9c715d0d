# libhes_interact: the window-independent interaction of hes-view (input events, the trackball
# manipulator, kiosk mode and its config). No GL and no GLFW: the window maps its callbacks to
# InputEvents, so the tests drive all of it with synthetic events and times.
find_package(nlohmann_json REQUIRED)

file(GLOB interact_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hes_interact STATIC ${interact_sources})
target_include_directories(hes_interact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hes_interact PUBLIC sg PRIVATE nlohmann_json::nlohmann_json)
