/**
 * The Listener's compare of what it heard with what reached the RelayMote (docs/LISTENER.md). No Swing.
 * In the link module because both jars use it: the Listener's {@code compare} and NetConsole's field-test
 * report ({@code process --report --listener}).
 */
package org.netconsole.link.compare;
