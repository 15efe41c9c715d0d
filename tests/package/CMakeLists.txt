# Installs this build tree into a temporary prefix and checks what a user and a plugin author
# get: the layout, plugins found beside the installed libsg, and an out-of-tree plugin built
# with find_package(HES). See run-package-test.sh.
if(TARGET hesplugin_osgt)
  set(expect_osgt 1)
else()
  set(expect_osgt 0)
endif()
add_test(NAME package_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run-package-test.sh
                 ${CMAKE_BINARY_DIR} ${CMAKE_INSTALL_LIBDIR} ${CMAKE_CXX_COMPILER} ${expect_osgt})
set_tests_properties(package_install PROPERTIES TIMEOUT 600 ENVIRONMENT "OSG_OPTIMIZER=OFF")
