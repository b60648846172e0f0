package org.netconsole.sim.output;

import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;

/** truth.json reading and writing (Jackson). */
public final class TruthJson {
    private static final ObjectMapper MAPPER = new ObjectMapper()
            .enable(SerializationFeature.INDENT_OUTPUT)
            .disable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES);

    private TruthJson() {}

    public static byte[] toBytes(GroundTruth truth) {
        try {
            return MAPPER.writeValueAsBytes(truth);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    public static GroundTruth read(Path file) throws IOException {
        return MAPPER.readValue(Files.readAllBytes(file), GroundTruth.class);
    }

    public static GroundTruth fromBytes(byte[] json) throws IOException {
        return MAPPER.readValue(json, GroundTruth.class);
    }
}
