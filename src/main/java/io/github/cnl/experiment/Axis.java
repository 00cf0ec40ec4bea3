package io.github.cnl.experiment;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.function.Function;
import java.util.function.Predicate;

/**
 * One named parameter of an experiment, as data: its name (the CSV column, and the option
 * {@code --name} with dashes for underscores), its type, its default, how a list of values is read
 * from an option and one value from a CSV field, its canonical text, the order of its values, the
 * range it accepts, and whether it enters the seed of an episode ({@link SeedPlan}).
 *
 * <p>An axis that enters the seed changes what an episode is (the arm, say), so two values give
 * unrelated random streams; one that does not (a learner parameter, a protocol count, a method)
 * leaves the postures and goals of an episode unchanged, so the cells that differ only there are
 * paired. Adding an axis is adding one definition like those of {@code ArmAxes} ({@code io.github.cnl.studies}); since a seed only
 * reads the seed axes whose value differs from their default, adding an axis reseeds nothing.
 *
 * @param <T> the type of its values
 */
public final class Axis<T> {

    private final String name;
    private final Class<T> type;
    private final T defaultValue;
    private final boolean seeded;
    private final Function<String, List<T>> listParser;
    private final Function<String, T> fieldParser;
    private final Function<T, String> formatter;
    private final Comparator<T> order;
    private final Predicate<T> accepts;
    private final String rule;
    private final String description;

    private Axis(Builder<T> b) {
        this.name = b.name;
        this.type = b.type;
        this.seeded = b.seeded;
        this.listParser = b.listParser;
        this.fieldParser = b.fieldParser;
        this.formatter = b.formatter;
        this.order = b.order;
        this.accepts = b.accepts;
        this.rule = b.rule;
        this.description = b.description;
        this.defaultValue = check(b.defaultValue);
    }

    private Axis(Axis<T> a, String description) {
        this.name = a.name;
        this.type = a.type;
        this.defaultValue = a.defaultValue;
        this.seeded = a.seeded;
        this.listParser = a.listParser;
        this.fieldParser = a.fieldParser;
        this.formatter = a.formatter;
        this.order = a.order;
        this.accepts = a.accepts;
        this.rule = a.rule;
        this.description = description;
    }

    /**
     * {@return this axis with that description (a new axis: an axis is identified by its instance)}
     *
     * @param text what the axis is, for help texts, e.g. {@code Joint counts}
     */
    public Axis<T> describedAs(String text) {
        return new Axis<>(this, Objects.requireNonNull(text, "text"));
    }

    /**
     * An integer axis whose lists take ranges {@code start:end:step} ({@link ListOption#ints}).
     *
     * @param name the name, lower case with underscores
     * @param defaultValue the default, accepted by {@code accepts}
     * @param seeded whether it enters the seed
     * @param accepts the values accepted
     * @param rule what is accepted, for messages, e.g. {@code >= 2}
     * @return the axis
     * @throws IllegalArgumentException if the name is malformed or the default not accepted
     */
    public static Axis<Integer> ints(String name, int defaultValue, boolean seeded, Predicate<Integer> accepts,
            String rule) {
        return new Builder<>(name, Integer.class, defaultValue, seeded, accepts, rule)
                .lists(text -> ListOption.ints(option(name), text))
                .fields(field -> Csv.parseInt(new String[] {field}, 0, name))
                .format(v -> Integer.toString(v))
                .order(Comparator.naturalOrder()).build();
    }

    /**
     * A decimal axis whose lists take exact decimal ranges ({@link ListOption#doubles}); -0 is read
     * as 0 and values are written by {@link Double#toString(double)}.
     *
     * @param name the name, lower case with underscores
     * @param defaultValue the default, accepted by {@code accepts}
     * @param seeded whether it enters the seed
     * @param accepts the values accepted (NaN and infinities are always refused)
     * @param rule what is accepted, for messages, e.g. {@code in (0, 1]}
     * @return the axis
     * @throws IllegalArgumentException if the name is malformed or the default not accepted
     */
    public static Axis<Double> doubles(String name, double defaultValue, boolean seeded,
            Predicate<Double> accepts, String rule) {
        return new Builder<>(name, Double.class, defaultValue + 0.0, seeded,
                v -> Double.isFinite(v) && accepts.test(v), rule)
                .lists(text -> ListOption.doubles(option(name), text))
                .fields(field -> Csv.parseDouble(new String[] {field}, 0, name) + 0.0)
                .format(v -> Double.toString(v))
                .order(Comparator.naturalOrder()).build();
    }

    /**
     * An axis of enum constants, written in lower case and read in any case, ordered as declared.
     *
     * @param name the name, lower case with underscores
     * @param type the enum type
     * @param defaultValue the default
     * @param seeded whether it enters the seed
     * @param <E> the enum type
     * @return the axis
     * @throws IllegalArgumentException if the name is malformed
     */
    public static <E extends Enum<E>> Axis<E> enums(String name, Class<E> type, E defaultValue, boolean seeded) {
        List<String> names = new ArrayList<>();
        for (E e : type.getEnumConstants()) {
            names.add(e.name().toLowerCase(Locale.ROOT));
        }
        return new Builder<>(name, type, defaultValue, seeded, v -> true, "one of " + String.join(", ", names))
                .lists(text -> ListOption.enums(option(name), text, type))
                .fields(field -> {
                    for (E e : type.getEnumConstants()) {
                        if (e.name().toLowerCase(Locale.ROOT).equals(field)) {
                            return e;
                        }
                    }
                    throw new IllegalArgumentException(name + " must be " + String.join(" or ", names) + ", got '"
                            + field + "'");
                })
                .format(v -> v.name().toLowerCase(Locale.ROOT))
                .order(Comparator.naturalOrder()).build();
    }

    /**
     * An axis of any type with its own reading and writing of one value; lists are comma-separated
     * values without ranges.
     *
     * @param name the name, lower case with underscores
     * @param type the type
     * @param defaultValue the default
     * @param seeded whether it enters the seed
     * @param parser reads one trimmed value, throwing IllegalArgumentException if it cannot
     * @param formatter writes one value: the canonical text, without comma or line break
     * @param order the order of the values in files
     * @param <T> the type
     * @return the axis
     * @throws IllegalArgumentException if the name is malformed
     */
    public static <T> Axis<T> of(String name, Class<T> type, T defaultValue, boolean seeded,
            Function<String, T> parser, Function<T, String> formatter, Comparator<T> order) {
        return new Builder<>(name, type, defaultValue, seeded, v -> true, "a valid value")
                .lists(text -> ListOption.of(option(name), text, parser))
                .fields(parser).format(formatter).order(order).build();
    }

    /**
     * A single-valued axis whose one value may itself hold commas (a map, say): its option is read
     * whole by {@code parser}, and it is meant for a setting of a study, not a column.
     *
     * @param name the name, lower case with underscores
     * @param type the type
     * @param defaultValue the default
     * @param seeded whether it enters the seed
     * @param parser reads the whole option text, throwing IllegalArgumentException if it cannot
     * @param formatter writes the value: the canonical text, without line break
     * @param <T> the type
     * @return the axis
     * @throws IllegalArgumentException if the name is malformed
     */
    public static <T> Axis<T> whole(String name, Class<T> type, T defaultValue, boolean seeded,
            Function<String, T> parser, Function<T, String> formatter) {
        return new Builder<>(name, type, defaultValue, seeded, v -> true, "a valid value")
                .lists(text -> List.of(parser.apply(text.trim())))
                .fields(parser).format(formatter).order((a, b) -> formatter.apply(a).compareTo(formatter.apply(b)))
                .build();
    }

    private static String option(String name) {
        return "--" + name.replace('_', '-');
    }

    /** {@return the name: the CSV column and the key in plan files} */
    public String name() {
        return name;
    }

    /** {@return the command-line option, {@code --} and the name with dashes for underscores} */
    public String option() {
        return option(name);
    }

    /** {@return what the axis is, for help texts; its name if it was not described} */
    public String description() {
        return description;
    }

    /** {@return the type of the values} */
    public Class<T> type() {
        return type;
    }

    /** {@return the default value} */
    public T defaultValue() {
        return defaultValue;
    }

    /** {@return whether a value other than the default enters the seed of an episode} */
    public boolean seeded() {
        return seeded;
    }

    /**
     * Reads an option's list: comma-separated values (ranges for numbers), each checked.
     *
     * @param text the option's text
     * @return the values, in first-seen order, without repeats
     * @throws IllegalArgumentException naming the option, or the axis and its accepted range
     */
    public List<T> parseList(String text) {
        List<T> values = listParser.apply(text);
        values.forEach(this::check);
        return values;
    }

    /**
     * Reads one value as {@link #format} writes it, checked.
     *
     * @param field the text
     * @return the value
     * @throws IllegalArgumentException naming the axis if the text is malformed or the value refused
     */
    public T parse(String field) {
        return check(fieldParser.apply(field));
    }

    /**
     * {@return its canonical text, the same for equal values}
     *
     * @param value a value of this axis
     * @throws ClassCastException if the value is not of the axis's type
     */
    public String format(Object value) {
        return formatter.apply(type.cast(value));
    }

    /**
     * {@return the value, cast}
     *
     * @param value a value of this axis
     * @throws IllegalArgumentException naming the axis and the accepted range if it is refused
     */
    public T check(Object value) {
        Objects.requireNonNull(value, name);
        if (!type.isInstance(value)) {
            throw new IllegalArgumentException(name + " must be a " + type.getSimpleName() + ", got "
                    + value.getClass().getSimpleName());
        }
        T v = type.cast(value);
        if (!accepts.test(v)) {
            throw new IllegalArgumentException(name + " must be " + rule + ", got " + v);
        }
        return v;
    }

    /**
     * Compares two values of this axis in file order.
     *
     * @param a a value
     * @param b another
     * @return negative, zero or positive
     */
    public int compare(Object a, Object b) {
        return order.compare(type.cast(a), type.cast(b));
    }

    /** {@return the name} */
    @Override
    public String toString() {
        return name;
    }

    private static final class Builder<T> {
        private final String name;
        private final Class<T> type;
        private final T defaultValue;
        private final boolean seeded;
        private final Predicate<T> accepts;
        private final String rule;
        private final String description;
        private Function<String, List<T>> listParser;
        private Function<String, T> fieldParser;
        private Function<T, String> formatter;
        private Comparator<T> order;

        Builder(String name, Class<T> type, T defaultValue, boolean seeded, Predicate<T> accepts, String rule) {
            Objects.requireNonNull(name, "name");
            if (!name.matches("[a-z][a-z0-9_]*")) {
                throw new IllegalArgumentException("axis name must be lower case letters, digits and underscores,"
                        + " starting with a letter, got '" + name + "'");
            }
            this.name = name;
            this.type = Objects.requireNonNull(type, "type");
            this.defaultValue = Objects.requireNonNull(defaultValue, "defaultValue");
            this.seeded = seeded;
            this.accepts = Objects.requireNonNull(accepts, "accepts");
            this.rule = Objects.requireNonNull(rule, "rule");
            this.description = name;
        }

        Builder<T> lists(Function<String, List<T>> p) {
            listParser = Objects.requireNonNull(p, "parser");
            return this;
        }

        Builder<T> fields(Function<String, T> p) {
            fieldParser = Objects.requireNonNull(p, "parser");
            return this;
        }

        Builder<T> format(Function<T, String> f) {
            formatter = Objects.requireNonNull(f, "formatter");
            return this;
        }

        Builder<T> order(Comparator<T> o) {
            order = Objects.requireNonNull(o, "order");
            return this;
        }

        Axis<T> build() {
            return new Axis<>(this);
        }
    }
}
