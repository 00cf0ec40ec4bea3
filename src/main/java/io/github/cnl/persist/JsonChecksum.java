package io.github.cnl.persist;

import io.github.cnl.persist.InvalidLearnerFileException.Reason;
import io.github.cnl.persist.JsonInput.JsonNumber;
import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/**
 * The checksum of a learner file: {@code "sha256:"} followed by the 64 lowercase hexadecimal digits
 * of the SHA-256 of the canonical text of the document's root object without its own
 * {@value #FIELD} member. The canonical text is compact and independent of layout: an object is
 * {@code {"name":value,...}} with its members sorted by name (by {@link String#compareTo}), an array
 * {@code [value,...]}, a string quoted with {@code "} and {@code \} escaped by a backslash and the
 * characters below U+0020 as {@code \}{@code u00xx} (lowercase hexadecimal), every other character
 * as itself, a number exactly as its text in the file, and {@code true}, {@code false},
 * {@code null}; the whole encoded in UTF-8. So any change to a value, a name or the text of a number
 * (even one that parses to the same double) changes the checksum, while changes of whitespace do not.
 */
final class JsonChecksum {

    /** The name of the root member that holds the checksum. */
    static final String FIELD = "checksum";

    private static final String PREFIX = "sha256:";
    private static final char[] HEX = "0123456789abcdef".toCharArray();

    private JsonChecksum() {
    }

    /**
     * @param root a document's root object as {@link JsonInput} reads it or a writer builds it
     * @return the checksum of everything in it but its {@value #FIELD} member
     */
    static String of(Map<String, Object> root) {
        StringBuilder text = new StringBuilder(1 << 12);
        object(text, root, true);
        MessageDigest sha;
        try {
            sha = MessageDigest.getInstance("SHA-256");
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("every Java platform provides SHA-256", e);
        }
        byte[] digest = sha.digest(text.toString().getBytes(StandardCharsets.UTF_8));
        StringBuilder hex = new StringBuilder(PREFIX.length() + 2 * digest.length).append(PREFIX);
        for (byte b : digest) {
            hex.append(HEX[(b >> 4) & 0xF]).append(HEX[b & 0xF]);
        }
        return hex.toString();
    }

    /**
     * Checks that a document's checksum matches its content.
     *
     * @param root the root object, whose {@value #FIELD} member must be present
     * @throws InvalidLearnerFileException ({@link Reason#CORRUPTED}) if the checksum is missing or not
     *     a string, ({@link Reason#CHECKSUM_MISMATCH}) if it does not match
     */
    static void verify(JsonObject root) throws InvalidLearnerFileException {
        String written = root.string(FIELD);
        String actual = of(root.members());
        if (!actual.equals(written)) {
            throw new InvalidLearnerFileException(Reason.CHECKSUM_MISMATCH, root.file()
                    + " does not match its checksum: it was changed or damaged after it was saved (the file says \""
                    + abbreviate(written) + "\", its content gives \"" + actual + "\")", null);
        }
    }

    private static String abbreviate(String s) {
        return s.length() > 80 ? s.substring(0, 80) + "..." : s;
    }

    @SuppressWarnings("unchecked")
    private static void value(StringBuilder out, Object v) {
        if (v instanceof Map<?, ?> map) {
            object(out, (Map<String, Object>) map, false);
        } else if (v instanceof List<?> list) {
            out.append('[');
            for (int i = 0; i < list.size(); i++) {
                if (i > 0) {
                    out.append(',');
                }
                value(out, list.get(i));
            }
            out.append(']');
        } else if (v instanceof String s) {
            string(out, s);
        } else if (v instanceof JsonNumber n) {
            out.append(n.text());
        } else if (v instanceof Boolean b) {
            out.append(b.booleanValue() ? "true" : "false");
        } else if (v == JsonInput.NULL) {
            out.append("null");
        } else {
            throw new IllegalArgumentException("not a JSON tree value: " + v);
        }
    }

    private static void object(StringBuilder out, Map<String, Object> members, boolean root) {
        List<String> names = new ArrayList<>(members.keySet());
        names.sort(null);
        out.append('{');
        boolean first = true;
        for (String name : names) {
            if (root && name.equals(FIELD)) {
                continue;
            }
            if (!first) {
                out.append(',');
            }
            first = false;
            string(out, name);
            out.append(':');
            value(out, members.get(name));
        }
        out.append('}');
    }

    private static void string(StringBuilder out, String s) {
        out.append('"');
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c == '"' || c == '\\') {
                out.append('\\').append(c);
            } else if (c < 0x20) {
                out.append("\\u00").append(HEX[c >> 4]).append(HEX[c & 0xF]);
            } else {
                out.append(c);
            }
        }
        out.append('"');
    }
}
