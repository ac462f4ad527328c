# klopfdog's host OPEN-R SDK, laid out in the build tree like an installed OPEN_R_SDK, so an
# OPEN-R program's own Makefile builds it for the simulated ERS-7:
#   make OPENRSDK_ROOT=${CMAKE_BINARY_DIR}/openr-host-sdk
#
#   bin/mipsel-linux-g++, bin/mipsel-linux-strip   the build's g++ (C++98, pedantic, PIC) and strip
#   OPEN_R/bin/stubgen2, mkbin, gzcp               stubgen2.cpp, mkbin, gzcp here
#   OPEN_R/include                                 a link to robot/openr_host/include
#   OPEN_R/lib/libOPENR.so                         the host runtime (klopfdog_openr_host)
#   OPEN_R/lib/libObjectComm.a, libInternet.a, libantMCOOP.a, libERA201D1.a, libOFSpub.a,
#   libapsys.a, libmcoopstub.a     every other library Sony's OPEN_R/lib has: empty archives,
#                                  as libOPENR.so has it all
set(KLOPFDOG_OPENR_SDK ${CMAKE_BINARY_DIR}/openr-host-sdk CACHE INTERNAL "the host OPEN-R SDK tree")
set(sdk ${KLOPFDOG_OPENR_SDK})
file(MAKE_DIRECTORY ${sdk}/bin ${sdk}/OPEN_R/bin ${sdk}/OPEN_R/lib)

add_executable(klopfdog_stubgen2 stubgen2.cpp)
set_target_properties(klopfdog_stubgen2 PROPERTIES OUTPUT_NAME stubgen2 RUNTIME_OUTPUT_DIRECTORY ${sdk}/OPEN_R/bin)
klopfdog_warnings(klopfdog_stubgen2)

set_target_properties(klopfdog_openr_host PROPERTIES OUTPUT_NAME OPENR LIBRARY_OUTPUT_DIRECTORY ${sdk}/OPEN_R/lib
                                                     POSITION_INDEPENDENT_CODE ON)
# An SDK function declared but not defined fails here, not when an object is loaded. (The
# sanitizers' runtime comes with the executable, so their builds cannot ask this.)
if(NOT KLOPFDOG_SANITIZE)
  target_link_options(klopfdog_openr_host PRIVATE -Wl,--no-undefined)
endif()

set(executable OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(KLOPFDOG_SDK_CXX ${CMAKE_CXX_COMPILER})
set(KLOPFDOG_SDK_STRIP ${CMAKE_STRIP})
if(NOT KLOPFDOG_SDK_STRIP)
  find_program(KLOPFDOG_SDK_STRIP strip REQUIRED)
endif()
configure_file(mipsel-linux-g++.in ${sdk}/bin/mipsel-linux-g++ @ONLY FILE_PERMISSIONS ${executable})
configure_file(mipsel-linux-strip.in ${sdk}/bin/mipsel-linux-strip @ONLY FILE_PERMISSIONS ${executable})
configure_file(mkbin ${sdk}/OPEN_R/bin/mkbin COPYONLY FILE_PERMISSIONS ${executable})
configure_file(gzcp ${sdk}/OPEN_R/bin/gzcp COPYONLY FILE_PERMISSIONS ${executable})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/robot/openr_host/include ${sdk}/OPEN_R/include SYMBOLIC)
foreach(lib ObjectComm Internet antMCOOP ERA201D1 OFSpub apsys mcoopstub)
  file(WRITE ${sdk}/OPEN_R/lib/lib${lib}.a "!<arch>\n")  # an archive without members
endforeach()

# Everything the SDK tree needs built: `cmake --build ... --target openr-host-sdk`.
add_custom_target(openr-host-sdk ALL DEPENDS klopfdog_stubgen2 klopfdog_openr_host)

# libOPENR.so is a shared object: whatever static library it links must be PIC too. Checked
# once every directory has declared its targets.
function(klopfdog_require_pic target chain)
  get_target_property(libs ${target} LINK_LIBRARIES)
  get_target_property(interface ${target} INTERFACE_LINK_LIBRARIES)
  foreach(lib IN LISTS libs interface)
    if(NOT TARGET ${lib})
      continue()
    endif()
    get_target_property(type ${lib} TYPE)
    get_target_property(imported ${lib} IMPORTED)
    if(imported OR NOT type MATCHES "STATIC_LIBRARY|OBJECT_LIBRARY")
      continue()
    endif()
    get_target_property(pic ${lib} POSITION_INDEPENDENT_CODE)
    if(NOT pic)
      message(FATAL_ERROR "${chain} -> ${lib}: a static library linked into the shared runtime libOPENR.so "
                          "must set POSITION_INDEPENDENT_CODE ON")
    endif()
    klopfdog_require_pic(${lib} "${chain} -> ${lib}")
  endforeach()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL klopfdog_require_pic klopfdog_openr_host klopfdog_openr_host)
