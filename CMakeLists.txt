cmake_minimum_required(VERSION 3.25)
project(ToonAlgo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the core is linked into the Python module later

# KDE extra-cmake-modules conventions (see ../shared/docs/build-notes.md).
find_package(ECM 5.100 REQUIRED NO_MODULE)
list(APPEND CMAKE_MODULE_PATH ${ECM_MODULE_PATH})
set(QT_MAJOR_VERSION 6)
include(KDEInstallDirs)
include(KDECMakeSettings)
include(KDECompilerSettings NO_POLICY_SCOPE)
include(ECMSetupVersion)
include(ECMAddTests)
include(FeatureSummary)

# KDECompilerSettings defaults to -fno-exceptions; the core, Boost and nlohmann-json need them.
kde_enable_exceptions()
# KDECMakeSettings turns AUTOMOC/AUTORCC/AUTOUIC on everywhere; only the Qt tests need moc.
set(CMAKE_AUTOMOC OFF)
set(CMAKE_AUTORCC OFF)
set(CMAKE_AUTOUIC OFF)

ecm_setup_version(${PROJECT_VERSION}
    VARIABLE_PREFIX TOONALGO
    VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/toonalgo/version.h)

option(TOONALGO_WERROR "Treat warnings as errors" OFF)
option(TOONALGO_BUILD_TESTS "Build the QtTest suite" ON)
option(TOONALGO_BUILD_BENCH "Build benchmarks" ON)
option(TOONALGO_FUZZ "Build the libFuzzer targets (clang; the fuzz preset)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(OpenCVModules REQUIRED)  # cmake/FindOpenCVModules.cmake
find_package(Boost 1.74 REQUIRED)        # header-only Boost.Graph
find_package(pugixml REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)  # libnanoflann-dev (header only)

if(TOONALGO_WERROR)
    add_compile_options(-Werror)
endif()

add_subdirectory(libtoonalgo)
add_subdirectory(svg_io)
add_subdirectory(opentoonz_plugin)
add_subdirectory(krita_plugin)
add_subdirectory(cli)

if(TOONALGO_BUILD_BENCH)
    add_subdirectory(bench)
endif()
if(TOONALGO_FUZZ)
    add_subdirectory(fuzz)
endif()

if(TOONALGO_BUILD_TESTS AND BUILD_TESTING)
    find_package(Qt6 6.2 REQUIRED COMPONENTS Core Test)
    add_subdirectory(tests)
endif()

feature_summary(WHAT ALL FATAL_ON_MISSING_REQUIRED_PACKAGES)
