# placeholder: the CLI work replaces this file
