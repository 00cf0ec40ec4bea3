package io.github.cnl.experiment;

import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.function.Function;

/**
 * Parses the value lists of a sweep's options: comma-separated items, each a single value or a
 * range {@code start:end:step} (or {@code start:end}, step 1) holding start, start + step, ...
 * up to end inclusive, e.g. {@code 0:16:2} = 0, 2, ..., 16 and {@code 2,3,6,10:30:10}.
 *
 * <p>Values keep their first-seen order and repeated values are dropped. Decimal ranges are
 * stepped exactly in decimal, so {@code 0.01:0.03:0.01} gives the doubles of 0.01, 0.02 and 0.03.
 * Every malformed list gives an {@link IllegalArgumentException} whose message names the option,
 * the list and what is wrong with it; a single value that is refused gets the option and what is
 * wrong with it alone (for a name, the accepted names), not the word "list".
 */
public final class ListOption {

    /** The most values one list may expand to: a guard against a mistyped range. */
    public static final int MAX_VALUES = 10_000;

    private ListOption() {
    }

    /**
     * Parses a list of integers.
     *
     * @param option the option's name, for messages (e.g. {@code --joints})
     * @param text the list, e.g. {@code 2,3,6} or {@code 0:16:2}
     * @return the values, in first-seen order, without repeats
     * @throws IllegalArgumentException if the list is empty or malformed
     */
    public static List<Integer> ints(String option, String text) {
        List<Integer> values = new ArrayList<>();
        for (String item : items(option, text)) {
            String[] parts = item.split(":", -1);
            if (parts.length == 1) {
                values.add(parseInt(option, text, item));
                continue;
            }
            checkRangeShape(option, text, item, parts);
            long start = parseInt(option, text, parts[0].trim());
            long end = parseInt(option, text, parts[1].trim());
            long step = parts.length == 3 ? parseInt(option, text, parts[2].trim()) : 1;
            checkRange(option, text, item, Long.compare(start, end), step > 0,
                    (end - start) / Math.max(step, 1) + 1);
            for (long v = start; v <= end; v += step) {
                values.add((int) v);
            }
        }
        return distinct(values);
    }

    /**
     * Parses a list of finite decimal numbers.
     *
     * @param option the option's name, for messages (e.g. {@code --precision})
     * @param text the list, e.g. {@code 0.01,0.03} or {@code 0:16:2}
     * @return the values, in first-seen order, without repeats ({@code -0} is read as 0)
     * @throws IllegalArgumentException if the list is empty or malformed
     */
    public static List<Double> doubles(String option, String text) {
        List<Double> values = new ArrayList<>();
        for (String item : items(option, text)) {
            String[] parts = item.split(":", -1);
            if (parts.length == 1) {
                values.add(toDouble(option, text, parseDecimal(option, text, item)));
                continue;
            }
            checkRangeShape(option, text, item, parts);
            BigDecimal start = parseDecimal(option, text, parts[0].trim());
            BigDecimal end = parseDecimal(option, text, parts[1].trim());
            BigDecimal step = parts.length == 3 ? parseDecimal(option, text, parts[2].trim()) : BigDecimal.ONE;
            boolean stepPositive = step.signum() > 0;
            long count = 0;
            if (stepPositive && start.compareTo(end) <= 0) {
                BigDecimal steps = end.subtract(start).divideToIntegralValue(step);
                count = steps.compareTo(BigDecimal.valueOf(MAX_VALUES)) >= 0 ? Long.MAX_VALUE
                        : steps.longValue() + 1;
            }
            checkRange(option, text, item, start.compareTo(end), stepPositive, count);
            for (BigDecimal v = start; v.compareTo(end) <= 0; v = v.add(step)) {
                values.add(toDouble(option, text, v));
            }
        }
        return distinct(values);
    }

    /**
     * Parses a list of enum constants, case-insensitively (ranges are not allowed).
     *
     * @param option the option's name, for messages (e.g. {@code --goals})
     * @param text the list, e.g. {@code area,radius}
     * @param type the enum type
     * @param <E> the enum type
     * @return the constants, in first-seen order, without repeats
     * @throws IllegalArgumentException if the list is empty or names an unknown constant
     */
    public static <E extends Enum<E>> List<E> enums(String option, String text, Class<E> type) {
        List<E> values = new ArrayList<>();
        for (String item : items(option, text)) {
            E found = null;
            for (E constant : type.getEnumConstants()) {
                if (constant.name().equalsIgnoreCase(item)) {
                    found = constant;
                }
            }
            if (found == null) {
                throw error(option, text, "'" + item + "' is not one of " + names(type));
            }
            values.add(found);
        }
        return distinct(values);
    }

    /**
     * Parses a list of anything with a per-item parser (no ranges).
     *
     * @param option the option's name, for messages
     * @param text the list
     * @param parser turns one trimmed item into a value, throwing IllegalArgumentException if it cannot
     * @param <T> the value type
     * @return the values, in first-seen order, without repeats
     * @throws IllegalArgumentException if the list is empty or an item is rejected
     */
    public static <T> List<T> of(String option, String text, Function<String, T> parser) {
        List<T> values = new ArrayList<>();
        for (String item : items(option, text)) {
            try {
                values.add(parser.apply(item));
            } catch (IllegalArgumentException e) {
                throw error(option, text, (isList(text) ? "'" + item + "': " : "") + e.getMessage());
            }
        }
        return distinct(values);
    }

    private static List<String> items(String option, String text) {
        if (text == null || text.isBlank()) {
            throw new IllegalArgumentException(option + ": expected a value or a comma-separated list, got nothing");
        }
        String[] raw = text.split(",", -1);
        List<String> items = new ArrayList<>(raw.length);
        for (int i = 0; i < raw.length; i++) {
            String item = raw[i].trim();
            if (item.isEmpty()) {
                throw error(option, text, "item " + (i + 1) + " is empty");
            }
            items.add(item);
        }
        return items;
    }

    private static void checkRangeShape(String option, String text, String item, String[] parts) {
        if (parts.length > 3) {
            throw error(option, text, "range '" + item + "' must be start:end or start:end:step");
        }
    }

    private static void checkRange(String option, String text, String item, int startVsEnd,
            boolean stepPositive, long count) {
        if (!stepPositive) {
            throw error(option, text, "range '" + item + "' must have a step > 0");
        }
        if (startVsEnd > 0) {
            throw error(option, text, "range '" + item + "' must have start <= end");
        }
        if (count > MAX_VALUES) {
            throw error(option, text, "range '" + item + "' has more than " + MAX_VALUES + " values");
        }
    }

    private static int parseInt(String option, String text, String item) {
        try {
            return Integer.parseInt(item);
        } catch (NumberFormatException e) {
            throw error(option, text, "'" + item + "' is not an integer");
        }
    }

    private static BigDecimal parseDecimal(String option, String text, String item) {
        try {
            return new BigDecimal(item);
        } catch (NumberFormatException e) {
            throw error(option, text, "'" + item + "' is not a decimal number");
        }
    }

    private static double toDouble(String option, String text, BigDecimal value) {
        // Through the decimal string, which Double.parseDouble rounds correctly; + 0.0 turns -0 into 0.
        double d = Double.parseDouble(value.toString()) + 0.0;
        if (Double.isInfinite(d)) {
            throw error(option, text, "'" + value + "' is too large");
        }
        return d;
    }

    private static <T> List<T> distinct(List<T> values) {
        Set<T> seen = new LinkedHashSet<>(values);
        return List.copyOf(seen);
    }

    private static <E extends Enum<E>> String names(Class<E> type) {
        List<String> names = new ArrayList<>();
        for (E constant : type.getEnumConstants()) {
            names.add(constant.name().toLowerCase(Locale.ROOT));
        }
        return String.join(", ", names);
    }

    private static IllegalArgumentException error(String option, String text, String what) {
        return new IllegalArgumentException(option + ": " + (isList(text) ? "malformed list '" + text + "': " : "")
                + what);
    }

    /** Whether a text is a list: several items or a range, not one value. */
    private static boolean isList(String text) {
        return text.contains(",") || text.contains(":");
    }
}
