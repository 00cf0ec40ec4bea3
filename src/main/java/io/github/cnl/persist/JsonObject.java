package io.github.cnl.persist;

import io.github.cnl.persist.InvalidLearnerFileException.Reason;
import io.github.cnl.persist.JsonInput.JsonNumber;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * Typed, checked access to one JSON object read by {@link JsonInput}: every accessor names the field
 * by its path from the root ({@code contexts[3].start[1]}) when it is missing or holds the wrong type,
 * and {@link #requireNoOtherFields()} refuses fields nobody asked for. Numbers are converted from
 * their exact text: a {@code double} as {@link Double#parseDouble} gives it, a {@code long} only
 * from an integer within range. Non-finite doubles are the strings {@code "NaN"}, {@code "Infinity"}
 * and {@code "-Infinity"}.
 */
final class JsonObject {

    private final Map<String, Object> members;
    private final String path;
    private final String file;
    private final Set<String> asked = new HashSet<>();

    private JsonObject(Map<String, Object> members, String path, String file) {
        this.members = members;
        this.path = path;
        this.file = file;
    }

    /**
     * @param root the root value of a document
     * @param file the file's name for messages
     * @param kind what the file should be, for the message if the root is not an object
     * @return the root object
     * @throws InvalidLearnerFileException ({@link Reason#NOT_A_CNL_FILE}) if the root is not an object
     */
    @SuppressWarnings("unchecked")
    static JsonObject root(Object root, String file, String kind) throws InvalidLearnerFileException {
        if (!(root instanceof Map)) {
            throw new InvalidLearnerFileException(Reason.NOT_A_CNL_FILE,
                    file + " is not " + kind + ": it holds " + describe(root) + ", not a JSON object", null);
        }
        return new JsonObject((Map<String, Object>) root, "", file);
    }

    /** @return the file's name, for messages */
    String file() {
        return file;
    }

    /** @return the members as read, in file order (not to be modified) */
    Map<String, Object> members() {
        return members;
    }

    /** @return the names of the members, in file order */
    List<String> names() {
        return new ArrayList<>(members.keySet());
    }

    /**
     * @param name a field name
     * @return whether the field is present
     */
    boolean has(String name) {
        return members.containsKey(name);
    }

    /** @return this object's path from the root, {@code "(root)"} for the root */
    String where() {
        return path.isEmpty() ? "(root)" : path;
    }

    /**
     * @param name a field name
     * @return the field's path from the root
     */
    String path(String name) {
        return path.isEmpty() ? name : path + "." + name;
    }

    /**
     * @param what what is wrong, naming the field
     * @param cause the underlying error, or {@code null}
     * @return an exception saying the file is corrupted and why
     */
    InvalidLearnerFileException corrupted(String what, Throwable cause) {
        return new InvalidLearnerFileException(Reason.CORRUPTED, file + " is corrupted: " + what, cause);
    }

    String string(String name) throws InvalidLearnerFileException {
        Object v = required(name);
        if (!(v instanceof String)) {
            throw wrongType(path(name), "a string", v);
        }
        return (String) v;
    }

    long longValue(String name) throws InvalidLearnerFileException {
        return toLong(required(name), path(name));
    }

    long nonNegativeLong(String name) throws InvalidLearnerFileException {
        long v = longValue(name);
        if (v < 0) {
            throw corrupted(path(name) + " must be >= 0, got " + v, null);
        }
        return v;
    }

    int intValue(String name) throws InvalidLearnerFileException {
        Object v = required(name);
        if (!(v instanceof JsonNumber)) {
            throw wrongType(path(name), "an integer", v);
        }
        long l = toLong(v, path(name));
        if (l < Integer.MIN_VALUE || l > Integer.MAX_VALUE) {
            throw corrupted(path(name) + " must be a 32-bit integer, got " + l, null);
        }
        return (int) l;
    }

    double doubleValue(String name) throws InvalidLearnerFileException {
        return toDouble(required(name), path(name));
    }

    double[] doubles(String name) throws InvalidLearnerFileException {
        List<Object> items = array(name);
        double[] a = new double[items.size()];
        for (int i = 0; i < a.length; i++) {
            a[i] = toDouble(items.get(i), path(name) + "[" + i + "]");
        }
        return a;
    }

    /** An array of arrays of doubles, such as {@code [[1.0, 2.0], [3.0, 4.0]]}. */
    double[][] doubleArrays(String name) throws InvalidLearnerFileException {
        List<Object> items = array(name);
        double[][] a = new double[items.size()][];
        for (int k = 0; k < a.length; k++) {
            Object row = items.get(k);
            String where = path(name) + "[" + k + "]";
            if (!(row instanceof List)) {
                throw wrongType(where, "an array", row);
            }
            List<?> values = (List<?>) row;
            a[k] = new double[values.size()];
            for (int i = 0; i < a[k].length; i++) {
                a[k][i] = toDouble(values.get(i), where + "[" + i + "]");
            }
        }
        return a;
    }

    List<String> strings(String name) throws InvalidLearnerFileException {
        List<Object> items = array(name);
        List<String> list = new ArrayList<>(items.size());
        for (int i = 0; i < items.size(); i++) {
            Object v = items.get(i);
            if (!(v instanceof String)) {
                throw wrongType(path(name) + "[" + i + "]", "a string", v);
            }
            list.add((String) v);
        }
        return list;
    }

    long[] longs(String name) throws InvalidLearnerFileException {
        List<Object> items = array(name);
        long[] a = new long[items.size()];
        for (int i = 0; i < a.length; i++) {
            a[i] = toLong(items.get(i), path(name) + "[" + i + "]");
        }
        return a;
    }

    @SuppressWarnings("unchecked")
    JsonObject object(String name) throws InvalidLearnerFileException {
        Object v = required(name);
        if (!(v instanceof Map)) {
            throw wrongType(path(name), "an object", v);
        }
        return new JsonObject((Map<String, Object>) v, path(name), file);
    }

    @SuppressWarnings("unchecked")
    List<JsonObject> objects(String name) throws InvalidLearnerFileException {
        List<Object> items = array(name);
        List<JsonObject> list = new ArrayList<>(items.size());
        for (int i = 0; i < items.size(); i++) {
            Object v = items.get(i);
            String p = path(name) + "[" + i + "]";
            if (!(v instanceof Map)) {
                throw wrongType(p, "an object", v);
            }
            list.add(new JsonObject((Map<String, Object>) v, p, file));
        }
        return list;
    }

    /** @throws InvalidLearnerFileException if the object has a field no accessor asked for */
    void requireNoOtherFields() throws InvalidLearnerFileException {
        for (String name : members.keySet()) {
            if (!asked.contains(name)) {
                throw corrupted("unknown field " + path(name), null);
            }
        }
    }

    @SuppressWarnings("unchecked")
    private List<Object> array(String name) throws InvalidLearnerFileException {
        Object v = required(name);
        if (!(v instanceof List)) {
            throw wrongType(path(name), "an array", v);
        }
        return (List<Object>) v;
    }

    private Object required(String name) throws InvalidLearnerFileException {
        asked.add(name);
        Object v = members.get(name);
        if (v == null) {
            throw corrupted("field " + path(name) + " is missing", null);
        }
        return v;
    }

    private long toLong(Object v, String where) throws InvalidLearnerFileException {
        String text;
        if (v instanceof JsonNumber number && number.integral()) {
            text = number.text();
        } else if (v instanceof String s) {
            text = s;
        } else {
            throw wrongType(where, "an integer", v);
        }
        try {
            return Long.parseLong(text);
        } catch (NumberFormatException e) {
            throw corrupted(where + " must be a 64-bit integer, got \"" + text + "\"", e);
        }
    }

    private double toDouble(Object v, String where) throws InvalidLearnerFileException {
        if (v instanceof JsonNumber number) {
            double d = Double.parseDouble(number.text());
            if (Double.isInfinite(d)) {
                throw corrupted(where + " = " + number.text() + " is beyond the range of a double", null);
            }
            return d;
        }
        if (v instanceof String s) {
            switch (s) {
                case "NaN":
                    return Double.NaN;
                case "Infinity":
                    return Double.POSITIVE_INFINITY;
                case "-Infinity":
                    return Double.NEGATIVE_INFINITY;
                default:
                    break;
            }
        }
        throw wrongType(where, "a number (or \"NaN\", \"Infinity\", \"-Infinity\")", v);
    }

    private InvalidLearnerFileException wrongType(String where, String expected, Object v) {
        return corrupted(where + " must be " + expected + ", got " + describe(v), null);
    }

    private static String describe(Object v) {
        if (v instanceof Map) {
            return "an object";
        }
        if (v instanceof List) {
            return "an array";
        }
        if (v instanceof String s) {
            return "the string \"" + (s.length() > 40 ? s.substring(0, 40) + "..." : s) + "\"";
        }
        if (v instanceof JsonNumber n) {
            return "the number " + n.text();
        }
        return String.valueOf(v);
    }
}
