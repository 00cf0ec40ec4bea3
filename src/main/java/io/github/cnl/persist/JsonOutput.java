package io.github.cnl.persist;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.StreamWriteFeature;
import io.github.cnl.persist.JsonInput.JsonNumber;
import java.io.IOException;
import java.io.OutputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/**
 * Writes pretty-printed JSON with Jackson's streaming generator, in the conventions that
 * {@link JsonObject} reads back: a finite {@code double} as the shortest decimal that parses back to
 * the same bits, a non-finite one as the string {@code "NaN"}, {@code "Infinity"} or
 * {@code "-Infinity"}, and a {@code long} that may exceed 2<sup>53</sup> as a decimal string, so that
 * tools reading JSON numbers as doubles cannot round it.
 *
 * <p>Documents are either streamed field by field or built first as a tree of the values
 * {@link JsonInput} reads (maps in insertion order, lists, strings, {@link JsonNumber}s holding
 * their exact text) and then written with {@link #writeTree}, so that the text written is exactly
 * the text a checksum was computed over ({@link JsonChecksum}).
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

    /**
     * @param v a double
     * @return its tree value: a number of text {@link Double#toString(double)} (the shortest decimal
     *     Java gives that parses back to the same bits), or the string {@code "NaN"},
     *     {@code "Infinity"} or {@code "-Infinity"}
     */
    static Object value(double v) {
        if (Double.isFinite(v)) {
            return new JsonNumber(Double.toString(v), false);
        }
        return Double.isNaN(v) ? "NaN" : v > 0 ? "Infinity" : "-Infinity";
    }

    /**
     * @param values doubles (not modified)
     * @return their tree values, in order
     */
    static List<Object> values(double[] values) {
        List<Object> list = new ArrayList<>(values.length);
        for (double v : values) {
            list.add(value(v));
        }
        return list;
    }

    /**
     * @param v an integer
     * @return its tree value, a JSON integer
     */
    static JsonNumber integer(long v) {
        return new JsonNumber(Long.toString(v), true);
    }

    /**
     * Writes a tree of values pretty-printed, numbers as their exact text.
     *
     * @param g the generator
     * @param v a map, list, string, {@link JsonNumber}, boolean or {@link JsonInput#NULL}
     * @throws IOException if writing fails
     */
    @SuppressWarnings("unchecked")
    static void writeTree(JsonGenerator g, Object v) throws IOException {
        if (v instanceof Map<?, ?> map) {
            g.writeStartObject();
            for (Map.Entry<String, Object> e : ((Map<String, Object>) map).entrySet()) {
                g.writeFieldName(e.getKey());
                writeTree(g, e.getValue());
            }
            g.writeEndObject();
        } else if (v instanceof List<?> list) {
            g.writeStartArray();
            for (Object item : list) {
                writeTree(g, item);
            }
            g.writeEndArray();
        } else if (v instanceof String s) {
            g.writeString(s);
        } else if (v instanceof JsonNumber n) {
            g.writeNumber(n.text());
        } else if (v instanceof Boolean b) {
            g.writeBoolean(b);
        } else if (v == JsonInput.NULL) {
            g.writeNull();
        } else {
            throw new IllegalArgumentException("not a JSON tree value: " + v);
        }
    }
}
