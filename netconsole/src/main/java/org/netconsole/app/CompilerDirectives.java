package org.netconsole.app;

import java.io.File;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.lang.invoke.MethodHandle;
import java.lang.invoke.MethodHandles;
import java.lang.invoke.MethodType;
import java.lang.reflect.Constructor;
import java.lang.reflect.Field;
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
        openToUs("java.management", "sun.management");
        openToUs("jdk.management", "com.sun.management.internal");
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

    /**
     * Opens {@code pkg} of {@code module} to this class's module, as {@code --add-opens} or the manifest's
     * {@code Add-Opens} would: through the JDK's own {@code Module.implAddOpens}, reached by the trusted lookup
     * ({@code Lookup.IMPL_LOOKUP}, read with {@code sun.misc.Unsafe}, which jdk.unsupported opens to every module).
     * Only for this JVM's run; a JDK without them throws, and the directive is not added.
     */
    static void openToUs(String module, String pkg) throws ReflectiveOperationException {
        Module m = ModuleLayer.boot().findModule(module).orElse(null);
        Module us = CompilerDirectives.class.getModule();
        if (m == null || m.isOpen(pkg, us)) {
            return; // absent: the lookups below fail and say so; opened already (tests, --add-opens)
        }
        Class<?> unsafeClass = Class.forName("sun.misc.Unsafe");
        Field theUnsafe = unsafeClass.getDeclaredField("theUnsafe");
        theUnsafe.setAccessible(true);
        Object unsafe = theUnsafe.get(null);
        Field impl = MethodHandles.Lookup.class.getDeclaredField("IMPL_LOOKUP");
        Object base = unsafeClass.getMethod("staticFieldBase", Field.class).invoke(unsafe, impl);
        Object offset = unsafeClass.getMethod("staticFieldOffset", Field.class).invoke(unsafe, impl);
        MethodHandles.Lookup trusted = (MethodHandles.Lookup)
                unsafeClass.getMethod("getObject", Object.class, long.class).invoke(unsafe, base, offset);
        MethodHandle open = trusted.findVirtual(
                Module.class, "implAddOpens", MethodType.methodType(void.class, String.class, Module.class));
        try {
            open.invoke(m, pkg, us);
        } catch (RuntimeException | Error e) {
            throw e;
        } catch (Throwable e) { // implAddOpens declares none
            throw new ReflectiveOperationException(e);
        }
    }
}
