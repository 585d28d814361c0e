# libhotm: one SHARED library holding the framework and every built-in module. It must be shared: the modules
# register themselves from static initialisers, which a static archive (or an unreferenced library under
# --as-needed) would drop. Every executable calls hotm::initialize() so that the link keeps libhotm.
file(GLOB_RECURSE HOTM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE HOTM_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp)

configure_file(src/core/Hotm_Version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/Hotm_Version.hpp @ONLY)
# The plugin interface stamp: a hash of the interface headers (re-made whenever one of them changes).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/interface_headers.txt _hotm_iface REGEX "^[^#]")
set(_hotm_iface_text "")
foreach(_h IN LISTS _hotm_iface)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/src/${_h} _hotm_t HEX)
  string(APPEND _hotm_iface_text "${_h}:${_hotm_t};")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${_h})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/interface_headers.txt)
string(SHA256 _hotm_iface_hash "${_hotm_iface_text}")
string(SUBSTRING ${_hotm_iface_hash} 0 16 HOTM_INTERFACE_STAMP)
configure_file(src/core/Hotm_InterfaceStamp.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/Hotm_InterfaceStamp.hpp @ONLY)

add_library(hotm SHARED ${HOTM_SOURCES})
add_library(HOTM::hotm ALIAS hotm)
target_include_directories(hotm PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hotm>)
target_link_libraries(hotm PUBLIC $<BUILD_INTERFACE:hotm_deps>)
# Installed consumers re-create hotm_deps through HotmDependencies.cmake and HOTMConfig.cmake links it.
target_compile_options(hotm PRIVATE -Wall -Wextra -Wno-unused-parameter)
set_target_properties(hotm PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

install(TARGETS hotm EXPORT HOTMTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hotm FILES_MATCHING PATTERN "*.hpp")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/core/Hotm_Version.hpp ${CMAKE_CURRENT_BINARY_DIR}/generated/core/Hotm_InterfaceStamp.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hotm/core)
