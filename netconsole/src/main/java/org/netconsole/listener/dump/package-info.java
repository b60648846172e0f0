/**
 * The Listener's view of the NavMote dump it hears (docs/LISTENER.md).
 * No Swing. It lives in the netconsole module, not the listener's, because the listener module depends on
 * netconsole and the field-test report ({@code process --report --listener}) uses it; a later split would put it
 * with the byte and packet layer it needs (app.io, app.model) in a module of its own.
 */
package org.netconsole.listener.dump;
