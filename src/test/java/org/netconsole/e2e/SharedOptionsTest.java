package org.netconsole.e2e;

import static org.assertj.core.api.Assertions.assertThat;

import java.lang.reflect.Field;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.netconsole.link.cli.LinkOptions;
import picocli.CommandLine;
import picocli.CommandLine.Model.OptionSpec;

/** {@code --source} and {@code --dialect} are link's one option group in every command of both jars. */
class SharedOptionsTest {

    /** "command --option: declaring class" for every --source and --dialect, recursively. */
    static List<String> declared(CommandLine cl, List<String> out) {
        for (OptionSpec o : cl.getCommandSpec().options()) {
            if (o.longestName().equals("--source") || o.longestName().equals("--dialect")) {
                Object member = o.userObject();
                Class<?> owner = member instanceof Field f ? f.getDeclaringClass() : null;
                out.add(cl.getCommandSpec().qualifiedName() + " " + o.longestName() + ": "
                        + (owner == null ? member : owner.getName()));
            }
        }
        cl.getSubcommands().values().forEach(sub -> declared(sub, out));
        return out;
    }

    @ParameterizedTest
    @ValueSource(strings = {"netconsole", "listener"})
    void everySourceAndDialectOptionIsLinksMixin(String jar) {
        List<String> found = declared(HelpTest.jar(jar).get(), new ArrayList<>());
        assertThat(found)
                .hasSizeGreaterThanOrEqualTo(jar.equals("netconsole") ? 4 : 3)
                .allMatch(
                        s -> s.endsWith(LinkOptions.class.getName() + "$Source")
                                || s.endsWith(LinkOptions.class.getName() + "$OptionalSource")
                                || s.endsWith(LinkOptions.class.getName() + "$DialectOption"),
                        "declared in LinkOptions");
    }
}
