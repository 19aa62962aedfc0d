# placeholder: runtime tests are added here
