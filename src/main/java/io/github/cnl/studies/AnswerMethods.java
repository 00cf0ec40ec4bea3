package io.github.cnl.studies;

import io.github.cnl.experiment.Axis;
import io.github.cnl.experiment.Cell;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.regex.Pattern;

/**
 * The registry of a comparison's {@link AnswerMethod}s, immutable: the methods {@code compare
 * --methods} reads by name, the values of its method axis ({@link #axis()}). The built-in methods are
 * registered in {@link #builtIn()}; another registry adds methods to them
 * ({@code AnswerMethods.builtIn().toBuilder().register(method).build()}) and is given to
 * {@link ArmStudies#comparison(AnswerMethods, io.github.cnl.experiment.ResultWriter)}.
 */
public final class AnswerMethods {

    /** What a method's name and aliases are made of; declared before the registry that checks them. */
    private static final Pattern NAME = Pattern.compile("[A-Za-z0-9][A-Za-z0-9_-]*");
    private static final String AXIS = "method";

    /** The posture of the nearest training end point: data only. */
    public static final AnswerMethod NEAREST_NEIGHBOUR = new NearestNeighborMethod();
    /** Damped least squares on the exact kinematics: data and the arm's model; the error floor. */
    public static final AnswerMethod DAMPED_LEAST_SQUARES = new DampedLeastSquaresMethod();
    /** The context learner without cooperation (k_N = 0). */
    public static final AnswerMethod LEARNER_WITHOUT_COOPERATION = new LearnerMethod("learner-kN0", false, List.of());
    /** The context learner with the best k_N of the arm ({@link ArmAxes#BEST_NEIGHBORHOOD}); alias {@code learner}. */
    public static final AnswerMethod LEARNER_BEST_NEIGHBORHOOD = new LearnerMethod("learner-kN-best", true,
            List.of("learner"));
    /** The open-loop Jacobian exploitation of a forward model learnt by context agents; executes nothing. */
    public static final AnswerMethod JACOBIAN = new JacobianMethod();
    /** The closed loop on the same forward model, {@link ArmAxes#ATTEMPTS} executions per goal. */
    public static final AnswerMethod CLOSED_LOOP = new ClosedLoopMethod();

    private static final AnswerMethods BUILT_IN = new Builder(List.of()).register(NEAREST_NEIGHBOUR)
            .register(DAMPED_LEAST_SQUARES).register(LEARNER_WITHOUT_COOPERATION).register(LEARNER_BEST_NEIGHBORHOOD)
            .register(JACOBIAN).register(CLOSED_LOOP).build();

    /** The methods a comparison runs by default: those that need no forward model. */
    public static final List<AnswerMethod> DEFAULT_METHODS = List.of(NEAREST_NEIGHBOUR, DAMPED_LEAST_SQUARES,
            LEARNER_WITHOUT_COOPERATION, LEARNER_BEST_NEIGHBORHOOD);

    private final List<AnswerMethod> methods;
    private final Map<String, AnswerMethod> byName;
    private final Axis<AnswerMethod> axis;

    private AnswerMethods(List<AnswerMethod> methods, Map<String, AnswerMethod> byName) {
        this.methods = List.copyOf(methods);
        this.byName = Map.copyOf(byName);
        this.axis = Axis.of(AXIS, AnswerMethod.class, LEARNER_BEST_NEIGHBORHOOD, false, this::named,
                AnswerMethod::name, (a, b) -> a.name().compareTo(b.name()))
                .describedAs("Methods compared: " + names());
    }

    /**
     * {@return the built-in methods, in this order: nearest-neighbour, damped-least-squares, learner-kN0,
     *     learner-kN-best (alias learner), jacobian, closed-loop}
     */
    public static AnswerMethods builtIn() {
        return BUILT_IN;
    }

    /** {@return a builder holding this registry's methods, to register more} */
    public Builder toBuilder() {
        return new Builder(methods);
    }

    /** {@return the methods, in the order they were registered} */
    public List<AnswerMethod> methods() {
        return methods;
    }

    /**
     * {@return the method}
     *
     * @param name a method's name or one of its aliases
     * @throws IllegalArgumentException if no method has that name
     */
    public AnswerMethod named(String name) {
        AnswerMethod m = byName.get(name);
        if (m == null) {
            throw new IllegalArgumentException("method must be one of " + names() + ", got '" + name + "'");
        }
        return m;
    }

    /**
     * {@return the methods' names, comma-separated, in the order they were registered, then their
     *     aliases in parentheses, e.g. {@code (learner: learner-kN-best)}}
     */
    public String names() {
        List<String> names = new ArrayList<>();
        List<String> aliases = new ArrayList<>();
        for (AnswerMethod m : methods) {
            names.add(m.name());
            for (String alias : m.aliases()) {
                aliases.add(alias + ": " + m.name());
            }
        }
        return String.join(", ", names) + (aliases.isEmpty() ? "" : " (" + String.join("; ", aliases) + ")");
    }

    /**
     * {@return the comparison's method axis of this registry: it reads this registry's names, writes a
     *     method by its name and orders methods by name; the default is learner-kN-best; of the
     *     built-in registry it is {@link ArmAxes#METHOD}}
     */
    public Axis<AnswerMethod> axis() {
        return axis;
    }

    /**
     * {@return the method of a comparison's cell, whichever registry's axis it holds}
     *
     * @param cell a cell of a comparison's schema
     * @throws IllegalArgumentException if the cell's schema has no method axis
     */
    public static AnswerMethod of(Cell cell) {
        return (AnswerMethod) cell.values().get(cell.schema().indexOf(AXIS));
    }

    /** Collects the methods of a registry, in order; a name is registered once. */
    public static final class Builder {

        private final List<AnswerMethod> methods = new ArrayList<>();
        private final Map<String, AnswerMethod> byName = new LinkedHashMap<>();

        private Builder(List<AnswerMethod> methods) {
            methods.forEach(this::register);
        }

        /**
         * Adds a method.
         *
         * @param method the method: its name and aliases made of letters, digits, '-' and '_', none
         *     registered yet
         * @return this builder
         * @throws IllegalArgumentException if a name is malformed or already registered, leaving the
         *     builder unchanged
         */
        public Builder register(AnswerMethod method) {
            Objects.requireNonNull(method, "method");
            List<String> names = new ArrayList<>();
            names.add(method.name());
            names.addAll(method.aliases());
            for (String n : names) {
                if (n == null || !NAME.matcher(n).matches()) {
                    throw new IllegalArgumentException("a method's name must be letters, digits, '-' and '_', got '"
                            + n + "'");
                }
                if (byName.containsKey(n) || names.indexOf(n) != names.lastIndexOf(n)) {
                    throw new IllegalArgumentException("method name '" + n + "' is registered already");
                }
            }
            methods.add(method);
            names.forEach(n -> byName.put(n, method));
            return this;
        }

        /** {@return the registry of the methods registered} */
        public AnswerMethods build() {
            return new AnswerMethods(methods, byName);
        }
    }
}
