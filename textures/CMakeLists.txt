# The generators of every texture image the demos use.
add_library(gltexlab_textures STATIC patterns.c env_patterns.c solid_patterns.c perlin.c
  sprite_patterns.c test_card.c)
target_include_directories(gltexlab_textures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(gltexlab_textures PRIVATE ${GLTEXLAB_WARNINGS})
target_link_libraries(gltexlab_textures PRIVATE m) # sqrt, fabs
