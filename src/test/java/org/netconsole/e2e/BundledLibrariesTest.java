package org.netconsole.e2e;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Properties;
import java.util.TreeSet;
import java.util.jar.JarEntry;
import java.util.jar.JarFile;
import org.junit.jupiter.api.Test;

/**
 * Help > About lists every third-party library the runnable jar bundles, at the version in it (issue 15
 * section 5): every class of netconsole.jar outside NetConsole is in a listed library's package, every
 * listed library has classes in the jar, and where the jar keeps a library's Maven properties their version
 * is the listed one. Needs the jar: runs in {@code mvn verify} (package before the e2e tests).
 */
class BundledLibrariesTest {
    static final Path JAR = Path.of("..", "netconsole", "target", "netconsole.jar");

    @Test
    void theAboutBoxListsExactlyTheLibrariesInTheJar() throws Exception {
        assumeTrue(Files.exists(JAR), "netconsole.jar is built by 'mvn package' / 'mvn verify'");
        try (JarFile jar = new JarFile(JAR.toFile())) {
            List<String[]> libs = new ArrayList<>();
            JarEntry list = jar.getJarEntry("org/netconsole/app/gui/licences.tsv");
            assertThat(list).as("the licence list is in the jar").isNotNull();
            try (BufferedReader r =
                    new BufferedReader(new InputStreamReader(jar.getInputStream(list), StandardCharsets.UTF_8))) {
                for (String line; (line = r.readLine()) != null; ) {
                    if (!line.isBlank() && !line.startsWith("#")) {
                        libs.add(line.split("\t"));
                    }
                }
            }
            TreeSet<String> unlisted = new TreeSet<>();
            TreeSet<String> used = new TreeSet<>();
            for (JarEntry e : Collections.list(jar.entries())) {
                String n = e.getName();
                if (!n.endsWith(".class")
                        || n.startsWith("META-INF/")
                        || n.startsWith("org/netconsole/")
                        || n.equals("module-info.class")) {
                    continue;
                }
                String pkg =
                        n.contains("/") ? n.substring(0, n.lastIndexOf('/')).replace('/', '.') : "";
                String owner = null;
                for (String[] l : libs) {
                    if ((pkg.equals(l[5]) || pkg.startsWith(l[5] + "."))
                            && (owner == null || l[5].length() > owner.length())) {
                        owner = l[5];
                    }
                }
                if (owner == null) {
                    unlisted.add(pkg);
                } else {
                    used.add(owner);
                }
            }
            assertThat(unlisted)
                    .as("packages in the jar that Help > About does not list")
                    .isEmpty();
            for (String[] l : libs) {
                assertThat(used)
                        .as(l[0] + " is listed: it has classes in the jar")
                        .contains(l[5]);
                assertThat(l[2]).as(l[0] + " version filled in by the build").doesNotContain("${");
                String[] ga = l[0].split(":");
                JarEntry pom = jar.getJarEntry("META-INF/maven/" + ga[0] + "/" + ga[1] + "/pom.properties");
                if (pom != null) {
                    Properties p = new Properties();
                    p.load(jar.getInputStream(pom));
                    assertThat(p.getProperty("version")).as(l[0] + " version").isEqualTo(l[2]);
                }
            }
        }
    }
}
