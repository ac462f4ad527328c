# The host stand-in for the OPEN-R API subset klopfdog's on-robot objects use
# (docs/openr.md has the table of what mirrors which SDK header). The headers are
# C++98, because the objects include them; the runtime behind them is C++20.
#
# The runtime is a shared library: the host SDK's OPEN_R/lib/libOPENR.so (sdk/), which the
# emulator links and every object's .bin (mkbin) links against, so one runtime serves both.
add_library(klopfdog_openr_host SHARED src/objcomm.cpp src/runtime.cpp src/ant.cpp src/ant_socket.cpp src/ms_files.cpp
                                       src/memory_stick.cpp src/connections.cpp src/system_time.cpp src/sdk_classes.cpp
                                       src/cycle.cpp src/openr_api.cpp src/camera.cpp src/robot_design.cpp
                                       src/recorders.cpp src/data_archive.cpp src/calendar_time.cpp)
target_include_directories(klopfdog_openr_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                      ${CMAKE_CURRENT_SOURCE_DIR}/include/R4000
                                                      ${CMAKE_CURRENT_SOURCE_DIR}/include/MCOOP
                                                      ${PROJECT_SOURCE_DIR}/robot/include)
klopfdog_warnings(klopfdog_openr_host)
# The memory-stick loader (src/memory_stick.cpp): dlopen, and zlib for the gzipped .BIN files.
find_package(ZLIB REQUIRED)
target_link_libraries(klopfdog_openr_host PRIVATE ZLIB::ZLIB ${CMAKE_DL_LIBS})
add_subdirectory(sdk)

# The stand-in's public headers alone must compile as C++98.
add_library(klopfdog_openr_host_headers_cxx98 OBJECT headers_cxx98.cc)
target_include_directories(klopfdog_openr_host_headers_cxx98 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                           ${CMAKE_CURRENT_SOURCE_DIR}/include/MCOOP ${CMAKE_CURRENT_SOURCE_DIR}/include/R4000
                           ${CMAKE_CURRENT_SOURCE_DIR}/headers_cxx98)
klopfdog_cxx98(klopfdog_openr_host_headers_cxx98)
