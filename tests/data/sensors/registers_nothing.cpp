// A plugin that registers no class, for the error test of
// tests/model/class_plugins_test.cpp.
int chitin_test_registers_nothing = 0;
