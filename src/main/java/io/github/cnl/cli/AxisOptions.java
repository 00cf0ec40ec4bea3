package io.github.cnl.cli;

import io.github.cnl.experiment.Axis;
import io.github.cnl.experiment.Grid;
import io.github.cnl.experiment.Schema;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;

/**
 * The options of a command made from a study's axes, one per axis: {@code --joints LIST} for a
 * column axis (comma-separated values or ranges {@code start:end:step}), {@code --train VALUE} for a
 * setting. A new axis in a study's schema is a new option of every command of that study, with its
 * description, its default and its checks, and no code here.
 */
final class AxisOptions {

    private AxisOptions() {
    }

    /** A command whose options include its study's axes. */
    interface Command {
        /** @return the schema whose axes are options */
        Schema schema();

        /** @return the values an option not given takes */
        Grid.Builder defaults();

        /**
         * @param axis an axis of the schema
         * @return the other names of its option, none by default
         */
        default String[] aliases(Axis<?> axis) {
            return new String[0];
        }

        /** @return whether each option takes one value only (a single configuration) */
        default boolean single() {
            return false;
        }

        /**
         * The grid read from the options, completed with what depends on other values: none by default.
         *
         * @param grid the grid read
         * @param given the options given on the command line, by their axis's name
         * @return the grid to run
         */
        default Grid.Builder completed(Grid.Builder grid, Set<String> given) {
            return grid;
        }
    }

    /**
     * Adds one option per axis of the command's schema to its spec, after its own options.
     *
     * @param spec the command's spec
     * @param command the command
     */
    static void add(CommandSpec spec, Command command) {
        Schema schema = command.schema();
        Grid defaults = command.defaults().build();
        for (Axis<?> axis : schema.axes()) {
            boolean one = command.single() || schema.settings().contains(axis);
            String text = defaults.text(axis);
            spec.addOption(OptionSpec.builder(names(axis, command)).type(String.class)
                    .paramLabel(one ? "VALUE" : "LIST")
                    .description(axis.description() + " (default: " + (text.isEmpty() ? "none" : text) + ").").build());
        }
    }

    /**
     * The names of an axis's option: its own, the British spelling of an option that has the word
     * "neighborhood" ({@code --neighbourhood}, {@code --neighbourhood-cap}), then the command's aliases.
     *
     * @param axis an axis of the command's schema
     * @param command the command
     * @return the names, the axis's own first
     */
    static String[] names(Axis<?> axis, Command command) {
        List<String> names = new ArrayList<>();
        names.add(axis.option());
        String british = britishSpelling(axis.option());
        if (!british.equals(axis.option())) {
            names.add(british);
        }
        names.addAll(List.of(command.aliases(axis)));
        return names.toArray(String[]::new);
    }

    /**
     * An option's name with "neighborhood" spelt "neighbourhood".
     *
     * @param option an option's name
     * @return the British spelling, or the name itself if it lacks the word
     */
    static String britishSpelling(String option) {
        return option.replace("neighborhood", "neighbourhood");
    }

    /**
     * Reads the options given into a grid builder holding the command's defaults.
     *
     * @param spec the command's spec, after parsing
     * @param command the command
     * @return the builder
     * @throws IllegalArgumentException if a list is malformed, a value is refused, or a single
     *         command gets several values
     */
    static Grid.Builder read(CommandSpec spec, Command command) {
        Grid.Builder grid = command.defaults();
        Set<String> given = new HashSet<>();
        for (Axis<?> axis : command.schema().axes()) {
            OptionSpec option = spec.findOption(axis.option());
            String text = option == null ? null : option.getValue();
            if (text != null) {
                parse(grid, axis, text, command.single());
                given.add(axis.name());
            }
        }
        return command.completed(grid, given);
    }

    private static <T> void parse(Grid.Builder grid, Axis<T> axis, String text, boolean single) {
        List<T> values = axis.parseList(text);
        if (single && values.size() > 1) {
            throw new IllegalArgumentException(axis.option() + " takes one value here, got " + values.size()
                    + " (a sweep takes lists)");
        }
        grid.values(axis, values);
    }
}
