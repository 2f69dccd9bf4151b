#pragma once
// Ctrl-C handling: the handler only sets a flag; long loops poll it and throw Interrupted,
// so destructors run and temporary outputs are removed (exit code 130).
namespace wavedir {

void install_interrupt_handler();
bool interrupt_requested();
void throw_if_interrupted();  // throws wavedir::Interrupted when the flag is set

}  // namespace wavedir
