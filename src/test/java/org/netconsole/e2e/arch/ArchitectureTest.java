package org.netconsole.e2e.arch;

import static com.tngtech.archunit.core.domain.JavaClass.Predicates.belongToAnyOf;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.equivalentTo;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.resideInAPackage;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.resideInAnyPackage;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.classes;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.dependencies.SlicesRuleDefinition.slices;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.tngtech.archunit.base.DescribedPredicate;
import com.tngtech.archunit.core.domain.JavaClass;
import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.lang.ArchRule;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.netconsole.core.archfixture.NeedsB;
import org.netconsole.core.archfixture.UsesFiles;
import org.netconsole.core.archfixture.UsesSwing;
import org.netconsole.core.archfixture2.NeedsA;

/**
 * Module and package rules (issue 16 §1), checked on the main classes of every module. A rule that
 * selects no class fails (ArchUnit's default), so an empty import cannot pass.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
class ArchitectureTest {
    private static final String CORE = "org.netconsole.core..";
    private static final String[] GUI_LIBRARIES = {"javax.swing..", "java.awt..", "org.jfree..", "com.formdev.."};

    private final JavaClasses main = new ClassFileImporter()
            .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
            // under verify a module's test classes come as its -tests.jar (dr-core's, for Measurements)
            .withImportOption(location -> !location.contains("-tests.jar"))
            .importPackages("org.netconsole");

    /** The brief: dr-core is JDK only (no GUI, no serial library, no other module). */
    static final ArchRule CORE_IS_JDK_ONLY = classes()
            .that()
            .resideInAPackage(CORE)
            .should()
            .onlyDependOnClassesThat()
            .resideInAnyPackage("java..", CORE)
            .because("dr-core is the pure core: JDK only");

    static final ArchRule CORE_HAS_NO_GUI = noClasses()
            .that()
            .resideInAPackage(CORE)
            .should()
            .dependOnClassesThat()
            .resideInAnyPackage("javax.swing..", "java.awt..")
            .because("dr-core runs headless under the CLI, the GUI and the listener");

    static final ArchRule CORE_HAS_NO_SERIAL_OR_NETWORK = noClasses()
            .that()
            .resideInAPackage(CORE)
            .should()
            .dependOnClassesThat()
            .resideInAnyPackage("com.fazecast..", "java.net..")
            .because("bytes reach dr-core through ByteSource; the ports and sockets live in netconsole");

    /** Streams (IOException, byte-array streams) are allowed; files, paths and channels are not. */
    static final ArchRule CORE_HAS_NO_FILE_IO = noClasses()
            .that()
            .resideInAPackage(CORE)
            .should()
            .dependOnClassesThat(resideInAnyPackage("java.nio.file..", "java.nio.channels..")
                    .or(belongToAnyOf(
                            java.io.File.class,
                            java.io.FileInputStream.class,
                            java.io.FileOutputStream.class,
                            java.io.FileReader.class,
                            java.io.FileWriter.class,
                            java.io.RandomAccessFile.class,
                            java.io.FileDescriptor.class)))
            .because("dr-core is one pure function from bytes or lines to a trajectory; callers do the I/O");

    /**
     * One known exception: disturbance's Slots keeps the walk's stops as trajectory's Stop record while
     * trajectory runs the disturbance check (a cycle through one record). It goes once Stop lives
     * outside trajectory (the StepTable split of issue 16 §3); the ignore names only that record.
     */
    static final ArchRule CORE_PACKAGES_FREE_OF_CYCLES = slices().matching("org.netconsole.core.(*)..")
            .should()
            .beFreeOfCycles()
            .ignoreDependency(
                    resideInAPackage("org.netconsole.core.disturbance.."),
                    equivalentTo(org.netconsole.core.trajectory.Stop.class));

    /**
     * java.awt.Component and its subclasses, by reflection: archunit.properties keeps the import to our
     * classes (resolving every JDK class they touch tripled the test's time), so supertypes of JDK
     * classes are not in the import.
     */
    static final DescribedPredicate<JavaClass> AWT_COMPONENT = DescribedPredicate.describe("are AWT components", c -> {
        try {
            return java.awt.Component.class.isAssignableFrom(
                    Class.forName(c.getName(), false, ArchitectureTest.class.getClassLoader()));
        } catch (ClassNotFoundException | LinkageError e) {
            return false;
        }
    });

    /** Maps draws map images with Java2D but has no Swing or AWT component, and no application class. */
    static final ArchRule MAPS_IS_SWING_FREE = noClasses()
            .that()
            .resideInAPackage("org.netconsole.maps..")
            .should()
            .dependOnClassesThat(resideInAnyPackage(
                            "javax.swing..", "java.awt.event..", "org.netconsole.app..", "org.netconsole.listener..")
                    .or(AWT_COMPONENT));

    static final ArchRule SIMULATOR_HAS_NO_GUI = noClasses()
            .that()
            .resideInAPackage("org.netconsole.sim..")
            .should()
            .dependOnClassesThat()
            .resideInAnyPackage(GUI_LIBRARIES)
            .orShould()
            .dependOnClassesThat()
            .resideInAnyPackage("org.netconsole.app..", "org.netconsole.listener..")
            .because("the simulator is the headless source of test data");

    /**
     * Only the entry point (Main) knows the GUI command; gateway, CLI, links, replay, session... do not.
     * One known exception: app.report draws the field-test report's figures with the GUI's painters
     * (MapBackdrop, PaperCharts, Palette) and JFreeChart, until they move to the toolkit module (issue 16 §1).
     */
    static final ArchRule NETCONSOLE_NON_GUI_PACKAGES_USE_NO_GUI = noClasses()
            .that()
            .resideInAPackage("org.netconsole.app..")
            .and()
            .resideOutsideOfPackages("org.netconsole.app.gui..", "org.netconsole.app.report..")
            .and()
            .doNotHaveFullyQualifiedName("org.netconsole.app.Main")
            .should()
            .dependOnClassesThat()
            .resideInAPackage("org.netconsole.app.gui..")
            .orShould()
            .dependOnClassesThat()
            .resideInAnyPackage(GUI_LIBRARIES);

    static final ArchRule LISTENER_USES_NO_NETCONSOLE_GUI = noClasses()
            .that()
            .resideInAPackage("org.netconsole.listener..")
            .should()
            .dependOnClassesThat()
            .resideInAnyPackage("org.netconsole.app..", "org.netconsole.sim..", "org.jfree..")
            .because("the listener depends on dr-core, maps, link and the Swing toolkit only (issue 16 §1)");

    /** link carries bytes for both applications: no Swing, no application class. */
    static final ArchRule LINK_IS_HEADLESS = noClasses()
            .that()
            .resideInAPackage("org.netconsole.link..")
            .should()
            .dependOnClassesThat()
            .resideInAnyPackage(
                    "javax.swing..",
                    "java.awt..",
                    "org.netconsole.app..",
                    "org.netconsole.listener..",
                    "org.netconsole.sim..");

    /** toolkit is generic Swing: it knows no NetConsole package. */
    static final ArchRule TOOLKIT_IS_GENERIC = noClasses()
            .that()
            .resideInAPackage("org.netconsole.toolkit..")
            .should()
            .dependOnClassesThat()
            .resideInAnyPackage(
                    "org.netconsole.app..",
                    "org.netconsole.listener..",
                    "org.netconsole.link..",
                    "org.netconsole.core..",
                    "org.netconsole.sim..",
                    "org.netconsole.maps..");

    @Test
    void coreIsJdkOnly() {
        CORE_IS_JDK_ONLY.check(main);
    }

    @Test
    void coreHasNoSwingOrAwt() {
        CORE_HAS_NO_GUI.check(main);
    }

    @Test
    void coreHasNoSerialPortOrNetwork() {
        CORE_HAS_NO_SERIAL_OR_NETWORK.check(main);
    }

    @Test
    void coreDoesNoFileIoBeyondStreams() {
        CORE_HAS_NO_FILE_IO.check(main);
    }

    @Test
    void corePackagesHaveNoCycles() {
        CORE_PACKAGES_FREE_OF_CYCLES.check(main);
    }

    @Test
    void mapsIsSwingFree() {
        MAPS_IS_SWING_FREE.check(main);
    }

    @Test
    void simulatorHasNoGui() {
        SIMULATOR_HAS_NO_GUI.check(main);
    }

    @Test
    void netconsoleNonGuiPackagesUseNoGui() {
        NETCONSOLE_NON_GUI_PACKAGES_USE_NO_GUI.check(main);
    }

    @Test
    void listenerUsesNoNetConsoleClass() {
        LISTENER_USES_NO_NETCONSOLE_GUI.check(main);
    }

    @Test
    void linkIsHeadless() {
        LINK_IS_HEADLESS.check(main);
    }

    @Test
    void toolkitIsGeneric() {
        TOOLKIT_IS_GENERIC.check(main);
    }

    /** The rules fail on classes that break them (fixtures in org.netconsole.core.archfixture*, test code). */
    @Test
    void theRulesCatchViolations() {
        JavaClasses swing = new ClassFileImporter().importClasses(UsesSwing.class);
        assertThatThrownBy(() -> CORE_HAS_NO_GUI.check(swing)).hasMessageContaining("javax.swing.JPanel");
        assertThatThrownBy(() -> CORE_IS_JDK_ONLY.check(swing)).hasMessageContaining("javax.swing.JPanel");
        JavaClasses files = new ClassFileImporter().importClasses(UsesFiles.class);
        assertThatThrownBy(() -> CORE_HAS_NO_FILE_IO.check(files))
                .hasMessageContaining("java.nio.file.Files")
                .hasMessageContaining("java.io.FileInputStream");
        assertThatThrownBy(() -> CORE_HAS_NO_SERIAL_OR_NETWORK.check(files)).hasMessageContaining("java.net.Socket");
        JavaClasses canvas =
                new ClassFileImporter().importClasses(org.netconsole.maps.archfixture.DrawsOnACanvas.class);
        assertThatThrownBy(() -> MAPS_IS_SWING_FREE.check(canvas)).hasMessageContaining("java.awt.Canvas");
        JavaClasses cycle = new ClassFileImporter().importClasses(NeedsA.class, NeedsB.class);
        assertThatThrownBy(() -> CORE_PACKAGES_FREE_OF_CYCLES.check(cycle)).hasMessageContaining("Cycle detected");
    }
}
