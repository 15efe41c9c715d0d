# Bundled defaults are made by the project's own code; the committed copies are checked against
# a fresh run of their generators by the tests.
add_executable(hes-make-sample-mesh generators/SampleMesh.cpp)
install(DIRECTORY sample DESTINATION ${CMAKE_INSTALL_DATADIR}/hes)
