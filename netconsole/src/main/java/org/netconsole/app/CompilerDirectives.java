package org.netconsole.app;

import java.io.File;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.lang.reflect.Constructor;
import java.lang.reflect.Method;
import java.nio.charset.StandardCharsets;

/**
 * Adds a HotSpot compiler directive to this JVM (what {@code jcmd PID Compiler.directives_add FILE} does) through
 * the JVM's own diagnostic-command entry, not the platform MBean server: about 7 ms instead of the 150 ms the
 * management classes and a NIO temp file (its SecureRandom) cost. The jar's manifest opens the two JDK packages
 * this needs ({@code Add-Opens}, honoured for {@code java -jar}); elsewhere (tests, another JVM, a later JDK that
 * moved them) it answers false and nothing changes: the run is only slower. Not a lambda anywhere: decode's
 * start-up runs this.
 */
final class CompilerDirectives {
    private CompilerDirectives() {}

    /** @return true when HotSpot answered that it added the directive ({@code json}, its JSON-like syntax) */
    static boolean add(String json) {
        File file = null;
        try {
            file = directiveFile();
            if (file == null) {
                return false;
            }
            try (OutputStream out = new FileOutputStream(file)) {
                out.write(json.getBytes(StandardCharsets.US_ASCII));
            }
            return added(execute("Compiler.directives_add " + file.getPath()));
        } catch (Exception | LinkageError e) { // not HotSpot, packages not opened, no temp dir: only slower
            return false;
        } finally {
            if (file != null) {
                file.delete();
            }
        }
    }

    static boolean added(Object answer) {
        return String.valueOf(answer).contains("1 compiler directives added");
    }

    /**
     * A new file in the temp dir, made with O_EXCL ({@code createNewFile}: an existing file or link of that name is
     * refused, not followed), or null. Named by the clock, not by SecureRandom or ProcessHandle, whose
     * initialisation costs more than the rest; a name taken only means no directive.
     */
    private static File directiveFile() throws IOException {
        File dir = new File(System.getProperty("java.io.tmpdir"));
        File f = new File(dir, "netconsole-directive-" + Long.toHexString(System.nanoTime()) + ".json");
        return f.createNewFile() ? f : null;
    }

    /** A diagnostic command run in this JVM by the JDK's implementation of the DiagnosticCommand MBean. */
    private static Object execute(String command) throws ReflectiveOperationException {
        Method vm = Class.forName("sun.management.ManagementFactoryHelper").getDeclaredMethod("getVMManagement");
        vm.setAccessible(true);
        // its class initialiser loads the native library the command entry lives in
        Class.forName("com.sun.management.internal.PlatformMBeanProviderImpl");
        Class<?> impl = Class.forName("com.sun.management.internal.DiagnosticCommandImpl");
        Constructor<?> make = impl.getDeclaredConstructor(Class.forName("sun.management.VMManagement"));
        make.setAccessible(true);
        Method run = impl.getDeclaredMethod("executeDiagnosticCommand", String.class);
        run.setAccessible(true);
        return run.invoke(make.newInstance(vm.invoke(null)), command);
    }
}
