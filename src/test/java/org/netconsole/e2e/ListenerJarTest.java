package org.netconsole.e2e;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Collections;
import java.util.List;
import java.util.TreeSet;
import java.util.jar.JarEntry;
import java.util.jar.JarFile;
import org.junit.jupiter.api.Test;

/**
 * listener.jar is the Listener and what it shares with NetConsole (dr-core, maps, link, toolkit), not
 * NetConsole itself (docs/ARCHITECTURE.md): no NetConsole application class, no JFreeChart, no simulator.
 * Needs the jar: runs in {@code mvn verify} (package before the e2e tests).
 */
class ListenerJarTest {
    static final Path JAR = Path.of("..", "listener", "target", "listener.jar");

    @Test
    void holdsTheListenerAndTheSharedModulesOnly() throws Exception {
        assumeTrue(Files.exists(JAR), "listener.jar is built by 'mvn package' / 'mvn verify'");
        TreeSet<String> packages = new TreeSet<>();
        try (JarFile jar = new JarFile(JAR.toFile())) {
            for (JarEntry e : Collections.list(jar.entries())) {
                String n = e.getName();
                if (n.endsWith(".class") && n.contains("/")) {
                    packages.add(n.substring(0, n.lastIndexOf('/')).replace('/', '.'));
                }
            }
        }
        assertThat(packages)
                .as("NetConsole's application, JFreeChart, the simulator")
                .noneMatch(p -> p.equals("org.netconsole.app")
                        || p.startsWith("org.netconsole.app.")
                        || p.startsWith("org.jfree")
                        || p.equals("org.netconsole.sim")
                        || p.startsWith("org.netconsole.sim."));
        for (String shared : List.of(
                "org.netconsole.listener",
                "org.netconsole.core.wire",
                "org.netconsole.maps",
                "org.netconsole.link.source",
                "org.netconsole.link.compare",
                "org.netconsole.toolkit",
                "picocli",
                "com.fazecast.jSerialComm",
                "com.formdev.flatlaf")) {
            assertThat(packages).as("listener.jar's packages").contains(shared);
        }
    }
}
