# libhes_seeds: the seed-picking view of the clinic flow (issue 7): the three orthogonal slices of
# a volume and a 3D pane of them, seeds placed by clicks, the threshold window tinted live. The
# pane geometry and the controller need no GL (tests drive them with synthetic events); drawing
# goes through render::Renderer and render::TextOverlay into whatever framebuffer is bound.
file(GLOB seeds_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hes_seeds STATIC ${seeds_sources})
set_target_properties(hes_seeds PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(hes_seeds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hes_seeds PUBLIC sg pipeline hes_render hes_interact)
