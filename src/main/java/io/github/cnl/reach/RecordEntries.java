package io.github.cnl.reach;

import java.lang.reflect.Constructor;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.RecordComponent;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * Writes the components of a settings record as string entries and reads them back, whatever
 * components the record has: each component {@code c} of a record saved under a prefix {@code p} is
 * the entry {@code p.c}, a {@code double} as {@link Double#toString(double)} gives it (so it reads
 * back to the same bits, {@code Infinity} included), an {@code int}, a {@code long} and a
 * {@code boolean} in decimal and as {@code true}/{@code false}, an enumeration constant by its name,
 * a string as itself. Reading parses every component and calls the record's canonical constructor,
 * whose checks then apply; a missing entry, a text that is not of the component's type and a value
 * the constructor refuses are each an {@link IllegalArgumentException} naming the entry.
 */
final class RecordEntries {

    private RecordEntries() {
    }

    /**
     * @param prefix the entries' prefix, such as {@code reach}
     * @param value a record whose components are of the supported types
     * @return its entries, {@code prefix.component} to text, in component order
     * @throws IllegalArgumentException if a component has a type this class does not write
     */
    static Map<String, String> write(String prefix, Record value) {
        Map<String, String> entries = new LinkedHashMap<>();
        for (RecordComponent c : value.getClass().getRecordComponents()) {
            Object v;
            try {
                v = c.getAccessor().invoke(value);
            } catch (IllegalAccessException | InvocationTargetException e) {
                throw new IllegalStateException("cannot read " + prefix + "." + c.getName(), e);
            }
            entries.put(prefix + "." + c.getName(), text(prefix + "." + c.getName(), c.getType(), v));
        }
        return entries;
    }

    /**
     * Reads a record from its entries and removes them from the map.
     *
     * @param type the record's class
     * @param prefix the entries' prefix
     * @param entries the entries (the record's are removed)
     * @param where the place of the entries in messages, such as {@code settings}
     * @return the record, checked by its canonical constructor
     * @throws IllegalArgumentException naming the entry, if one is missing, not of its component's
     *     type, or refused by the constructor
     */
    static <R extends Record> R read(Class<R> type, String prefix, Map<String, String> entries, String where) {
        RecordComponent[] components = type.getRecordComponents();
        Class<?>[] types = new Class<?>[components.length];
        Object[] values = new Object[components.length];
        for (int i = 0; i < components.length; i++) {
            String key = prefix + "." + components[i].getName();
            types[i] = components[i].getType();
            String text = entries.remove(key);
            if (text == null) {
                throw new IllegalArgumentException(where + "." + key + " is missing");
            }
            values[i] = parse(where + "." + key, types[i], text);
        }
        try {
            Constructor<R> canonical = type.getDeclaredConstructor(types);
            return canonical.newInstance(values);
        } catch (InvocationTargetException e) {
            if (e.getCause() instanceof IllegalArgumentException refused) {
                throw new IllegalArgumentException(where + "." + prefix + ": " + refused.getMessage(), refused);
            }
            throw new IllegalStateException("cannot make " + type.getSimpleName(), e.getCause());
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException("cannot make " + type.getSimpleName(), e);
        }
    }

    private static String text(String key, Class<?> type, Object v) {
        if (type == double.class || type == int.class || type == long.class || type == boolean.class
                || type == String.class) {
            return String.valueOf(v);
        }
        if (type.isEnum()) {
            return ((Enum<?>) v).name();
        }
        throw new IllegalArgumentException(key + " is of type " + type.getName() + ", which is not written as text");
    }

    private static Object parse(String key, Class<?> type, String text) {
        try {
            if (type == double.class) {
                return Double.parseDouble(strict(text));
            }
            if (type == int.class) {
                return Integer.parseInt(text);
            }
            if (type == long.class) {
                return Long.parseLong(text);
            }
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(key + " must be " + (type == double.class ? "a number" : "an integer")
                    + " of type " + type.getName() + ", got \"" + text + "\"", e);
        }
        if (type == boolean.class) {
            if (!text.equals("true") && !text.equals("false")) {
                throw new IllegalArgumentException(key + " must be true or false, got \"" + text + "\"");
            }
            return Boolean.parseBoolean(text);
        }
        if (type == String.class) {
            return text;
        }
        if (type.isEnum()) {
            for (Object constant : type.getEnumConstants()) {
                if (((Enum<?>) constant).name().equals(text)) {
                    return constant;
                }
            }
            throw new IllegalArgumentException(key + " must be one of " + java.util.Arrays.toString(
                    type.getEnumConstants()) + ", got \"" + text + "\"");
        }
        throw new IllegalArgumentException(key + " is of type " + type.getName() + ", which is not read from text");
    }

    /** Refuses what {@link Double#parseDouble} would accept beyond plain decimals: spaces, hex, suffixes. */
    private static String strict(String text) {
        if (!text.matches("-?(Infinity|NaN|[0-9]+(\\.[0-9]+)?([eE]-?[0-9]+)?)")) {
            throw new NumberFormatException(text);
        }
        return text;
    }
}
