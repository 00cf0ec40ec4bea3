package io.github.cnl.studies;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerOption;
import io.github.cnl.experiment.Axis;
import io.github.cnl.experiment.Cell;
import java.util.Comparator;
import java.util.List;
import java.util.Objects;
import java.util.function.Function;

/**
 * A learner option ({@link LearnerOption}) as an axis of the studies: the axis takes the option's
 * name, default, accepted range and documentation, so the command-line option, the plan-file key and
 * the check all come from the declaration; a cell's value is set on a learner's configuration.
 *
 * @param option the option
 * @param axis its axis, of the option's axis name and default
 * @param <T> the type of its values
 */
record LearnerOptionAxis<T>(LearnerOption<T> option, Axis<T> axis) {

    LearnerOptionAxis {
        Objects.requireNonNull(option, "option");
        Objects.requireNonNull(axis, "axis");
        if (!axis.name().equals(option.axis()) || !axis.defaultValue().equals(option.defaultValue())) {
            throw new IllegalArgumentException("axis " + axis + " is not the axis of option " + option);
        }
    }

    /**
     * @param option a decimal option with a default
     * @return its axis, not in the seed
     */
    static Axis<Double> doubles(LearnerOption<Double> option) {
        return Axis.doubles(option.axis(), option.defaultValue(), false, option::accepts, option.range())
                .describedAs(option.doc());
    }

    /**
     * @param option an integer option with a default
     * @return its axis, not in the seed
     */
    static Axis<Integer> ints(LearnerOption<Integer> option) {
        return Axis.ints(option.axis(), option.defaultValue(), false, option::accepts, option.range())
                .describedAs(option.doc());
    }

    /**
     * @param option an option of enumeration constants with a default
     * @param spelling the text of each constant on the command line and in plan files, distinct
     * @param <E> the enumeration
     * @return its axis, not in the seed, ordered as the constants are declared
     */
    static <E extends Enum<E>> Axis<E> enums(LearnerOption<E> option, Function<E, String> spelling) {
        List<E> constants = List.of(option.type().getEnumConstants());
        List<String> texts = constants.stream().map(spelling).toList();
        Function<String, E> parser = text -> {
            int i = texts.indexOf(text);
            if (i < 0) {
                throw new IllegalArgumentException("--" + option.axis().replace('_', '-') + " must be "
                        + String.join(" or ", texts) + ", got '" + text + "'");
            }
            return constants.get(i);
        };
        return Axis.of(option.axis(), option.type(), option.defaultValue(), false, parser, spelling,
                Comparator.naturalOrder()).describedAs(option.doc());
    }

    /**
     * {@return whether the cell holds the option's default}
     *
     * @param cell a cell of a study with this axis
     */
    boolean atDefault(Cell cell) {
        return cell.get(axis).equals(option.defaultValue());
    }

    /**
     * {@return the builder with the cell's value of the option}
     *
     * @param builder a learner configuration's builder
     * @param cell a cell of a study with this axis
     */
    LearnerConfig.Builder apply(LearnerConfig.Builder builder, Cell cell) {
        return option.set(builder, cell.get(axis));
    }
}
