# One folder per plugin: plugins/<slot>/<name>/CMakeLists.txt calls lwm_add_plugin.
file(GLOB LWM_PLUGIN_FOLDERS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*)
foreach(dir ${LWM_PLUGIN_FOLDERS})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
