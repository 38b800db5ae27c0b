// SPDX-License-Identifier: GPL-2.0-or-later
// The one source file of a precompiled-header host (cmake/VsrBuildSpeed.cmake): compiling it
// builds the header; the object itself is empty.
