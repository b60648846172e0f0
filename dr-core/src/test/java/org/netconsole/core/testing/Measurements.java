package org.netconsole.core.testing;

import java.io.IOException;
import java.lang.annotation.ElementType;
import java.lang.annotation.Retention;
import java.lang.annotation.RetentionPolicy;
import java.lang.annotation.Target;
import java.lang.reflect.Constructor;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.stream.Stream;

/**
 * Runs a measurement command: a class whose {@link Measurement} methods print the figures behind docs/
 * and assert nothing (the targets are asserted by the *Test classes, in the suite). Each module's
 * {@code measure} profile starts one with its test classpath:
 * {@code mvn -B -q -pl <module> -am test -DskipTests -Dmeasure=<Class> [-Dmeasure.args="<method> ..."]};
 * a name ending in {@code *} takes every measurement it starts.
 */
public final class Measurements {
    private Measurements() {}

    /** A measurement: an instance method with no parameters, run in a fresh temporary directory. */
    @Retention(RetentionPolicy.RUNTIME)
    @Target(ElementType.METHOD)
    public @interface Measurement {}

    /** {@code <class> [<measurement> ...]}: the exec:java entry point of the measure profiles. */
    public static void main(String[] args) throws Exception {
        if (args.length == 0) {
            throw new IllegalArgumentException("usage: Measurements <class> [<measurement> ...]");
        }
        run(Class.forName(args[0]), Arrays.copyOfRange(args, 1, args.length));
    }

    /** Runs the measurements of {@code type} named in {@code names} (all when none), in that order. */
    public static void run(Class<?> type, String... names) throws Exception {
        List<Method> all = Arrays.stream(type.getDeclaredMethods())
                .filter(m -> m.isAnnotationPresent(Measurement.class))
                .sorted(Comparator.comparing(Method::getName))
                .toList();
        List<Method> chosen = new ArrayList<>();
        for (String n : names.length == 0 ? new String[] {"*"} : names) {
            List<Method> hit = all.stream()
                    .filter(m -> n.endsWith("*")
                            ? m.getName().startsWith(n.substring(0, n.length() - 1))
                            : m.getName().equals(n))
                    .toList();
            if (hit.isEmpty()) {
                throw new IllegalArgumentException("no measurement '" + n + "' in " + type.getSimpleName()
                        + "; there are: "
                        + String.join(", ", all.stream().map(Method::getName).toList()));
            }
            chosen.addAll(hit);
        }
        for (Method m : chosen) {
            System.out.println("measurement " + type.getSimpleName() + "#" + m.getName());
            Path dir = Files.createTempDirectory(type.getSimpleName());
            try {
                m.setAccessible(true);
                m.invoke(instance(type, dir));
            } catch (InvocationTargetException e) {
                throw e.getCause() instanceof Exception x ? x : e;
            } finally {
                if (!Boolean.getBoolean("measure.keep")) delete(dir);
            }
        }
    }

    private static Object instance(Class<?> type, Path dir) throws ReflectiveOperationException {
        for (Constructor<?> c : type.getDeclaredConstructors()) {
            if (c.getParameterCount() == 1 && c.getParameterTypes()[0] == Path.class) {
                c.setAccessible(true);
                return c.newInstance(dir);
            }
        }
        Constructor<?> c = type.getDeclaredConstructor();
        c.setAccessible(true);
        return c.newInstance();
    }

    private static void delete(Path dir) throws IOException {
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : s.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(p);
            }
        }
    }
}
