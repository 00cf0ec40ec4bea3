package io.github.cnl.core;

import java.util.function.BiFunction;
import java.util.function.Function;
import java.util.function.Predicate;

/**
 * One option of a {@link LearnerConfig}, declared once ({@link LearnerOptions}): its name (the
 * builder's method, the record's component and the learner file's field), the name of its axis in
 * the studies (the command-line option {@code --axis-name} and the plan-file key), its type, its
 * default, the values it accepts with the text that says so, one line of documentation, and how it
 * is read from and set on a configuration. The builder's check, the learner file's field and the
 * studies' axis all come from this declaration.
 *
 * <p>Immutable.
 *
 * @param <T> the type of its values: {@link Double}, {@link Integer}, {@link Long} or an enumeration
 */
public final class LearnerOption<T> {

    private final String name;
    private final String axis;
    private final Class<T> type;
    private final T defaultValue;
    private final Predicate<T> accepts;
    private final String range;
    private final String why;
    private final String doc;
    private final boolean alwaysWritten;
    private final Function<LearnerConfig, T> getter;
    private final BiFunction<LearnerConfig.Builder, T, LearnerConfig.Builder> setter;

    private LearnerOption(Declaration<T> d) {
        this.name = Inputs.notNull(d.name, "name");
        this.axis = Inputs.notNull(d.axis, "axis");
        this.type = Inputs.notNull(d.type, "type");
        this.defaultValue = d.defaultValue;
        this.accepts = Inputs.notNull(d.accepts, "accepts");
        this.range = Inputs.notNull(d.range, "range");
        this.why = Inputs.notNull(d.why, "why");
        this.doc = Inputs.notNull(d.doc, "doc");
        this.alwaysWritten = d.alwaysWritten;
        this.getter = Inputs.notNull(d.getter, "getter");
        this.setter = Inputs.notNull(d.setter, "setter");
        if (defaultValue != null) {
            check(defaultValue);
        }
    }

    /**
     * {@return a declaration to complete}
     *
     * @param name the option's name in the builder, the record and the learner file, e.g.
     *     {@code precisionRange}
     * @param type the type of its values
     * @param <T> the type of its values
     */
    static <T> Declaration<T> declare(String name, Class<T> type) {
        return new Declaration<>(name, type);
    }

    /** {@return the option's name: the builder's method, the record's component, the learner file's field} */
    public String name() {
        return name;
    }

    /** {@return the name of its axis in the studies, lower case with underscores, e.g. {@code precision}} */
    public String axis() {
        return axis;
    }

    /** {@return the type of its values} */
    public Class<T> type() {
        return type;
    }

    /**
     * {@return the default value, or null for an option whose default depends on the configuration's
     *     shape (the young situations: n + 3)}
     */
    public T defaultValue() {
        return defaultValue;
    }

    /** {@return what it accepts, as in its messages, e.g. {@code in (0, 1]}} */
    public String range() {
        return range;
    }

    /** {@return one line of documentation, for help texts} */
    public String doc() {
        return doc;
    }

    /**
     * {@return whether the learner file always holds the field; otherwise only when the value is not
     *     the default, so that files of the paper's configuration keep the fields they had before the
     *     option existed}
     */
    public boolean alwaysWritten() {
        return alwaysWritten;
    }

    /**
     * {@return whether the value is accepted}
     *
     * @param value a value, not null
     */
    public boolean accepts(T value) {
        return accepts.test(Inputs.notNull(value, name));
    }

    /**
     * {@return the value, when accepted}
     *
     * @param value a value
     * @throws IllegalArgumentException naming the option and its range if the value is null or refused
     */
    public T check(T value) {
        return check(value, name);
    }

    /**
     * {@return the value, when accepted}
     *
     * @param value a value
     * @param as the name the message gives the value, e.g. a parameter's name
     * @throws IllegalArgumentException naming {@code as} and the option's range if the value is null or
     *     refused
     */
    public T check(T value, String as) {
        Inputs.notNull(value, as);
        if (!accepts.test(value)) {
            throw new IllegalArgumentException(as + " must be " + range + ", got " + value + why);
        }
        return value;
    }

    /**
     * {@return the option's value in a configuration}
     *
     * @param config a configuration
     */
    public T of(LearnerConfig config) {
        return getter.apply(Inputs.notNull(config, "config"));
    }

    /**
     * {@return the builder, with the option set to the value}
     *
     * @param builder a builder
     * @param value the value, checked as the builder's setter checks it
     * @throws IllegalArgumentException if the value is refused
     */
    public LearnerConfig.Builder set(LearnerConfig.Builder builder, T value) {
        return setter.apply(Inputs.notNull(builder, "builder"), value);
    }

    /**
     * {@return the builder, with the option set to the value, cast}
     *
     * @param builder a builder
     * @param value a value of the option's type
     * @throws IllegalArgumentException if the value is not of the option's type or is refused
     */
    public LearnerConfig.Builder setValue(LearnerConfig.Builder builder, Object value) {
        if (!type.isInstance(value)) {
            throw new IllegalArgumentException(name + " must be a " + type.getSimpleName() + ", got "
                    + (value == null ? "null" : value.getClass().getSimpleName()));
        }
        return set(builder, type.cast(value));
    }

    /** {@return the name} */
    @Override
    public String toString() {
        return name;
    }

    /**
     * A declaration being completed: {@link LearnerOptions} declares each option with one.
     *
     * @param <T> the type of the option's values
     */
    static final class Declaration<T> {
        private final String name;
        private final Class<T> type;
        private String axis;
        private T defaultValue;
        private Predicate<T> accepts = v -> true;
        private String range = "a valid value";
        private String why = "";
        private String doc;
        private boolean alwaysWritten;
        private Function<LearnerConfig, T> getter;
        private BiFunction<LearnerConfig.Builder, T, LearnerConfig.Builder> setter;

        private Declaration(String name, Class<T> type) {
            this.name = name;
            this.type = type;
        }

        Declaration<T> axis(String axisName) {
            this.axis = axisName;
            return this;
        }

        Declaration<T> byDefault(T value) {
            this.defaultValue = value;
            return this;
        }

        Declaration<T> accepts(Predicate<T> test, String text) {
            this.accepts = test;
            this.range = text;
            return this;
        }

        /** A reason appended to the refusal's message, starting with a space. */
        Declaration<T> because(String text) {
            this.why = text;
            return this;
        }

        Declaration<T> doc(String line) {
            this.doc = line;
            return this;
        }

        Declaration<T> alwaysWritten() {
            this.alwaysWritten = true;
            return this;
        }

        LearnerOption<T> access(Function<LearnerConfig, T> get,
                BiFunction<LearnerConfig.Builder, T, LearnerConfig.Builder> set) {
            this.getter = get;
            this.setter = set;
            return new LearnerOption<>(this);
        }
    }
}
