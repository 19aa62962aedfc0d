# placeholder: the fuzz target is added here
