package io.github.cnl.persist;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.StreamWriteFeature;
import java.io.IOException;
import java.io.OutputStream;

/**
 * Writes pretty-printed JSON with Jackson's streaming generator, in the conventions that
 * {@link JsonObject} reads back: a finite {@code double} as the shortest decimal that parses back to
 * the same bits, a non-finite one as the string {@code "NaN"}, {@code "Infinity"} or
 * {@code "-Infinity"}, and a {@code long} that may exceed 2<sup>53</sup> as a decimal string, so that
 * tools reading JSON numbers as doubles cannot round it.
 */
final class JsonOutput {

    private static final JsonFactory FACTORY = JsonFactory.builder()
            .disable(StreamWriteFeature.AUTO_CLOSE_TARGET)
            .build();

    private JsonOutput() {
    }

    /**
     * @param out where to write; not closed by the generator
     * @return a pretty-printing generator
     * @throws IOException if the generator cannot be created
     */
    static JsonGenerator open(OutputStream out) throws IOException {
        return FACTORY.createGenerator(out).useDefaultPrettyPrinter();
    }

    static void writeDouble(JsonGenerator g, double v) throws IOException {
        if (Double.isFinite(v)) {
            g.writeNumber(v);
        } else {
            g.writeString(Double.isNaN(v) ? "NaN" : v > 0 ? "Infinity" : "-Infinity");
        }
    }

    static void writeDouble(JsonGenerator g, String name, double v) throws IOException {
        g.writeFieldName(name);
        writeDouble(g, v);
    }

    static void writeDoubles(JsonGenerator g, String name, double[] values) throws IOException {
        g.writeArrayFieldStart(name);
        for (double v : values) {
            writeDouble(g, v);
        }
        g.writeEndArray();
    }

    static void writeLongAsString(JsonGenerator g, String name, long v) throws IOException {
        g.writeStringField(name, Long.toString(v));
    }
}
