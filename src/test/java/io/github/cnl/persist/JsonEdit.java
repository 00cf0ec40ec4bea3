package io.github.cnl.persist;

import com.fasterxml.jackson.core.JsonGenerator;
import io.github.cnl.persist.JsonInput.JsonNumber;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

/** Reads a JSON file into plain values, lets a test change them, and writes them back. */
final class JsonEdit {

    private JsonEdit() {
    }

    @SuppressWarnings("unchecked")
    static Map<String, Object> load(Path file) throws IOException {
        try (InputStream in = Files.newInputStream(file)) {
            return (Map<String, Object>) JsonInput.parse(in, file.toString());
        }
    }

    @SuppressWarnings("unchecked")
    static Map<String, Object> object(Map<String, Object> parent, String name) {
        return (Map<String, Object>) parent.get(name);
    }

    @SuppressWarnings("unchecked")
    static List<Object> array(Map<String, Object> parent, String name) {
        return (List<Object>) parent.get(name);
    }

    static JsonNumber number(String text) {
        return new JsonNumber(text, !text.contains(".") && !text.contains("e") && !text.contains("E"));
    }

    /** Writes the tree, with its checksum recomputed if it has one, so that only the edit is wrong. */
    @SuppressWarnings("unchecked")
    static void save(Object root, Path file) throws IOException {
        if (root instanceof Map<?, ?> map && map.containsKey(JsonChecksum.FIELD)) {
            ((Map<String, Object>) map).put(JsonChecksum.FIELD, JsonChecksum.of((Map<String, Object>) map));
        }
        saveUnsealed(root, file);
    }

    /** Writes the tree as it is, its checksum (if any) left as it was. */
    static void saveUnsealed(Object root, Path file) throws IOException {
        try (OutputStream out = Files.newOutputStream(file); JsonGenerator g = JsonOutput.open(out)) {
            JsonOutput.writeTree(g, root);
        }
    }
}
