# Install rules and the Debian package (issue 10, Build item 3).
#
#   cmake --install build --prefix P     # P/bin: lamas, lamas-store, lamas-referee, lamas-agent, lamas-walker
#                                        # P/share/lamas: profiles/, security/, games/, interop/, make_certs.sh
#   (cd build && cpack -G DEB)           # build/lamas_<version>_amd64.deb, prefix /usr
#                                        # (cpack builds the whole tree first, like `make install`)
#
# The executables find everything relative to themselves (/proc/self/exe):
# DDS profiles in <exe dir>/../share/lamas/profiles (common/dds/profile.cpp),
# make_certs.sh in <exe dir>/../share/lamas, and `lamas launch` starts the
# services from its own directory (common/net/process_group.cpp). No source
# path is compiled in; the build tree mirrors the installed layout with
# links in build/share/lamas, so build/bin/* run in place as before.
include(GNUInstallDirs)

set(LAMAS_SHARE_SUBDIR share/lamas)
set(lamas_share_items
  "deploy/profiles|profiles"
  "deploy/security|security"
  "common/games/examples|games"
  "deploy/interop|interop"
  "scripts/make_certs.sh|make_certs.sh")

# The build tree's share/lamas: one symbolic link per item into the sources.
set(build_share ${CMAKE_BINARY_DIR}/${LAMAS_SHARE_SUBDIR})
file(MAKE_DIRECTORY ${build_share})
foreach(item IN LISTS lamas_share_items)
  string(REPLACE "|" ";" pair "${item}")
  list(GET pair 0 from)
  list(GET pair 1 to)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${from} ${build_share}/${to} SYMBOLIC)
endforeach()

set(lamas_programs lamas)
if(LAMAS_WITH_DDS)
  list(APPEND lamas_programs lamas-store lamas-referee lamas-agent lamas-walker)
endif()
install(TARGETS ${lamas_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(DIRECTORY deploy/profiles/ DESTINATION ${LAMAS_SHARE_SUBDIR}/profiles
  FILES_MATCHING PATTERN "*.xml" PATTERN "README.md")
install(DIRECTORY deploy/security/ DESTINATION ${LAMAS_SHARE_SUBDIR}/security)
install(DIRECTORY common/games/examples/ DESTINATION ${LAMAS_SHARE_SUBDIR}/games)
install(DIRECTORY deploy/interop/ DESTINATION ${LAMAS_SHARE_SUBDIR}/interop)
install(PROGRAMS scripts/make_certs.sh DESTINATION ${LAMAS_SHARE_SUBDIR})

# CPack: one binary .deb. The Depends line comes from dpkg-shlibdeps over the
# installed executables (libfastrtps2.9, libfastcdr1, libprotobuf32, libc6,
# libstdc++6, libgcc-s1, ...: the packages owning the linked .so files).
# fastdds-tools gives `fastdds discovery` for discovery-server.xml and openssl
# runs make_certs.sh; neither is needed for the loopback default.
set(CPACK_PACKAGE_NAME lamas)
set(CPACK_PACKAGE_VENDOR "lamas")
set(CPACK_PACKAGE_CONTACT "lamas maintainers <lamas@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Learning automata for Markov games with stigmergy and entropy, networked over DDS")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fastdds-tools, openssl")
include(CPack)
