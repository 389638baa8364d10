# What `cmake --install` puts where (GNUInstallDirs: Debian's layout under
# the prefix), and the Debian package CPack makes of it (`cpack -G DEB` in
# the build folder, or scripts/package.sh). docs/install.md says what a
# user gets.
include(GNUInstallDirs)
install(TARGETS illum RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# src/gpu/shader_modules.cpp finds them from the executable: ../share/illum/shaders.
install(DIRECTORY ${ILLUM_SHADER_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/illum/shaders
        FILES_MATCHING PATTERN "*.spv" PATTERN "CMakeFiles" EXCLUDE)
install(FILES ${ILLUM_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# Where bash-completion loads a command's completion from when it is first completed.
install(FILES ${ILLUM_BASH_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME illum)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples FILES_MATCHING PATTERN "*.json")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME illum)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "illum developers <illum@invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "the classic local illumination models (Phong, Blinn-Phong; flat, Gouraud, Phong shading) on Vulkan")
set(CPACK_PACKAGE_DESCRIPTION
    "illum renders, shows, explains and benchmarks Phong's and Blinn-Phong's illumination over many lights, with flat, Gouraud and Phong shading and Whitted ray tracing, on any Vulkan 1.3 device, Mesa's lavapipe included: headless to PNG, PFM or PPM files, in a window, or as a benchmark of shading cost against the number of lights.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # illum_VERSION_ARCH.deb
set(CPACK_STRIP_FILES ON)  # the build's debug information stays in the build tree
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# Depends: computed by dpkg-shlibdeps from the libraries illum links (the
# Vulkan loader, GLFW, tinygltf, X11, ...), so it cannot drift from the build.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# A Vulkan driver: lavapipe runs everywhere; a machine with a GPU has its own.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "mesa-vulkan-drivers")
include(CPack)
