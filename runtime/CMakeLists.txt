# placeholder: the runtime-dynamics work replaces this file
add_library(chitin_runtime INTERFACE)
