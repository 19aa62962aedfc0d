# placeholder: the parser work replaces this file
add_library(chitin_parse INTERFACE)
