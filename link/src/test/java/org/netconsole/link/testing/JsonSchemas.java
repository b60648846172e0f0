package org.netconsole.link.testing;

import com.networknt.schema.Error;
import com.networknt.schema.InputFormat;
import com.networknt.schema.Schema;
import com.networknt.schema.SchemaRegistry;
import com.networknt.schema.SpecificationVersion;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/** A JSON document against one of the published schemas in the repository's docs/ (draft 2020-12). */
public final class JsonSchemas {
    private final Schema schema;
    private final String name;

    private JsonSchemas(String name, Schema schema) {
        this.name = name;
        this.schema = schema;
    }

    /** The schema {@code docs/<name>}, found above the module's working directory. */
    public static JsonSchemas docs(String name) {
        Path p = docsFile(name);
        try (InputStream in = Files.newInputStream(p)) {
            return new JsonSchemas(
                    name,
                    SchemaRegistry.withDefaultDialect(SpecificationVersion.DRAFT_2020_12)
                            .getSchema(in, InputFormat.JSON));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The repository's {@code docs/<name>}: tests run in a module folder or at the top. */
    public static Path docsFile(String name) {
        for (Path d = Path.of("").toAbsolutePath(); d != null; d = d.getParent()) {
            Path p = d.resolve("docs").resolve(name);
            if (Files.isRegularFile(p)) {
                return p;
            }
        }
        throw new IllegalStateException(
                "docs/" + name + " not found above " + Path.of("").toAbsolutePath());
    }

    /** What is wrong with {@code json} (empty: it is valid). */
    public List<String> errors(String json) {
        return schema.validate(json, InputFormat.JSON).stream()
                .map(Error::toString)
                .toList();
    }

    /**
     * After a command run with {@code args} that succeeded: when it is {@code command} with {@code --out DIR},
     * checks {@code DIR/file} (process's summary.json, say).
     */
    public void checkOutput(String command, String file, String... args) {
        List<String> a = List.of(args);
        int out = a.indexOf("--out");
        if (!a.isEmpty() && a.get(0).equals(command) && out >= 0 && out + 1 < a.size()) {
            check(Path.of(a.get(out + 1)).resolve(file));
        }
    }

    /** Throws an AssertionError naming every violation of the file. */
    public void check(Path file) {
        List<String> errors;
        try {
            errors = errors(Files.readString(file));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        if (!errors.isEmpty()) {
            throw new AssertionError(file + " does not follow docs/" + name + ":\n  " + String.join("\n  ", errors));
        }
    }
}
