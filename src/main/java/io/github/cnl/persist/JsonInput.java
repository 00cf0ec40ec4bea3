package io.github.cnl.persist;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParseException;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.core.StreamReadFeature;
import io.github.cnl.persist.InvalidLearnerFileException.Reason;
import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Reads a JSON document into plain values with Jackson's streaming parser: an object becomes a
 * {@code Map<String, Object>} in file order, an array a {@code List<Object>}, a string a
 * {@link String}, a number a {@link JsonNumber} keeping its exact text, {@code true}/{@code false} a
 * {@link Boolean} and {@code null} {@link #NULL}. Nothing is lost or rounded: the decoders turn the
 * text of a number into a {@code double} or {@code long} themselves.
 */
final class JsonInput {

    /** The JSON {@code null}. */
    static final Object NULL = new Object() {
        @Override
        public String toString() {
            return "null";
        }
    };

    private static final JsonFactory FACTORY = JsonFactory.builder()
            .enable(StreamReadFeature.STRICT_DUPLICATE_DETECTION)
            .build();

    /** A JSON number as written in the file. */
    record JsonNumber(String text, boolean integral) {
    }

    private JsonInput() {
    }

    /**
     * @param in the document (not closed)
     * @param file the file's name for messages
     * @return the root value
     * @throws InvalidLearnerFileException ({@link Reason#NOT_JSON}) if the document is empty,
     *     truncated, not JSON, has a duplicate field, or is followed by more content
     * @throws IOException if reading fails
     */
    static Object parse(InputStream in, String file) throws IOException {
        try (JsonParser parser = FACTORY.createParser(in)) {
            JsonToken first = parser.nextToken();
            if (first == null) {
                throw notJson(file, parser.currentLocation(), "the file is empty", null);
            }
            Object root = value(parser, first);
            if (parser.nextToken() != null) {
                throw notJson(file, parser.currentTokenLocation(), "more content after the end of the document", null);
            }
            return root;
        } catch (JsonProcessingException e) {
            throw notJson(file, e.getLocation(), e.getOriginalMessage(), e);
        }
    }

    private static Object value(JsonParser parser, JsonToken token) throws IOException {
        switch (token) {
            case START_OBJECT: {
                Map<String, Object> members = new LinkedHashMap<>();
                JsonToken t;
                while ((t = parser.nextToken()) == JsonToken.FIELD_NAME) {
                    String name = parser.currentName();
                    members.put(name, value(parser, next(parser)));
                }
                if (t != JsonToken.END_OBJECT) {
                    throw new JsonParseException(parser, "unexpected end of input inside an object");
                }
                return members;
            }
            case START_ARRAY: {
                List<Object> items = new ArrayList<>();
                JsonToken t;
                while ((t = next(parser)) != JsonToken.END_ARRAY) {
                    items.add(value(parser, t));
                }
                return items;
            }
            case VALUE_STRING:
                return parser.getText();
            case VALUE_NUMBER_INT:
                return new JsonNumber(parser.getText(), true);
            case VALUE_NUMBER_FLOAT:
                return new JsonNumber(parser.getText(), false);
            case VALUE_TRUE:
                return Boolean.TRUE;
            case VALUE_FALSE:
                return Boolean.FALSE;
            case VALUE_NULL:
                return NULL;
            default:
                throw new IllegalStateException("unexpected JSON token " + token);
        }
    }

    private static JsonToken next(JsonParser parser) throws IOException {
        JsonToken t = parser.nextToken();
        if (t == null) {
            throw new JsonParseException(parser, "unexpected end of input");
        }
        return t;
    }

    private static InvalidLearnerFileException notJson(String file, JsonLocation where, String detail, Throwable cause) {
        String at = where == null || where.getLineNr() < 0
                ? "" : " at line " + where.getLineNr() + ", column " + where.getColumnNr();
        return new InvalidLearnerFileException(Reason.NOT_JSON,
                file + " is truncated or not valid JSON" + at + (detail == null ? "" : " (" + firstLine(detail) + ")"),
                cause);
    }

    private static String firstLine(String s) {
        int nl = s.indexOf('\n');
        return nl < 0 ? s : s.substring(0, nl);
    }
}
