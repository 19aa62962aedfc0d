# placeholder: golden diagnostic tests are added here
