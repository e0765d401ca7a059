# The plot tests read PNGs back with cairo (cairo_image_surface_create_from_png) and check SVG
# output with a real XML parser (expat: libcairo2-dev -> libfontconfig-dev -> libexpat1-dev, so
# it is present wherever cairo's headers are; the SVG test skips with a message if it is not).
target_link_libraries(${target} PRIVATE PkgConfig::cairo)
find_package(EXPAT QUIET)
if(EXPAT_FOUND)
  target_link_libraries(${target} PRIVATE EXPAT::EXPAT)
  target_compile_definitions(${target} PRIVATE DANCECUT_HAVE_EXPAT=1)
endif()
