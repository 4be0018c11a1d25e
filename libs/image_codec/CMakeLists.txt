# Camera frames' formats (image_t's `format`): one decoder for every reader
# (the tracker, the line tracker) and the PNG encoder (see image_codec.hpp).
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)

add_library(hibre_image_codec STATIC image_codec.cpp)
# Included as "image_codec/image_codec.hpp".
target_include_directories(hibre_image_codec PUBLIC ${PROJECT_SOURCE_DIR}/libs)
target_link_libraries(hibre_image_codec PRIVATE PkgConfig::PNG)
hibre_warnings(hibre_image_codec)

# OpenCV's own PNG codec is the oracle: what we write, it reads; what it
# writes, we read.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
hibre_gtest(hibre_image_codec_test test/image_codec_test.cpp)
target_include_directories(hibre_image_codec_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(hibre_image_codec_test PRIVATE hibre_image_codec ${OpenCV_LIBS})
