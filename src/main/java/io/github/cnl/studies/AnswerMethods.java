package io.github.cnl.studies;

import io.github.cnl.experiment.Axis;
import io.github.cnl.experiment.Cell;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.regex.Pattern;

/**
 * The registry of the ways a query is answered from what was learnt, immutable: a comparison's
 * {@link AnswerMethod}s, which {@code compare --methods} reads by name (the values of its method axis,
 * {@link #axis()}), and the sweep's {@link ExploitationMethod}s, which {@code --exploitation} reads by
 * name (the values of {@link #exploitationAxis()}); the two kinds have names of their own. The
 * built-in ones are registered in {@link #builtIn()}; another registry adds to them
 * ({@code AnswerMethods.builtIn().toBuilder().register(method).build()}) and is given to
 * {@link ArmStudies#comparison(AnswerMethods, io.github.cnl.experiment.ResultWriter)} and
 * {@link ArmStudies#sweep(AnswerMethods)}.
 */
public final class AnswerMethods {

    /** What a method's name and aliases are made of; declared before the registry that checks them. */
    private static final Pattern NAME = Pattern.compile("[A-Za-z0-9][A-Za-z0-9_-]*");
    private static final String AXIS = "method";
    private static final String EXPLOITATION_AXIS = "exploitation";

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

    /** The paper's exploitation, the sweep's default: the task-generic episode of the cell. */
    public static final ExploitationMethod PAPER_EXPLOITATION = new PaperExploitation();
    /** The sweep's exploitation through learnt Jacobians, open loop or closed loop by {@link ArmAxes#ATTEMPTS}. */
    public static final ExploitationMethod JACOBIAN_EXPLOITATION = new LearntJacobianExploitation();
    /** The authors' original implementation's exploitation, planar arm only. */
    public static final ExploitationMethod ORIGINAL_EXPLOITATION = new OriginalExploitation();

    private static final AnswerMethods BUILT_IN = builder().register(NEAREST_NEIGHBOUR)
            .register(DAMPED_LEAST_SQUARES).register(LEARNER_WITHOUT_COOPERATION).register(LEARNER_BEST_NEIGHBORHOOD)
            .register(JACOBIAN).register(CLOSED_LOOP).registerExploitation(PAPER_EXPLOITATION)
            .registerExploitation(JACOBIAN_EXPLOITATION).registerExploitation(ORIGINAL_EXPLOITATION).build();

    /** The methods a comparison runs by default: those that need no forward model. */
    public static final List<AnswerMethod> DEFAULT_METHODS = List.of(NEAREST_NEIGHBOUR, DAMPED_LEAST_SQUARES,
            LEARNER_WITHOUT_COOPERATION, LEARNER_BEST_NEIGHBORHOOD);

    private final List<AnswerMethod> methods;
    private final Map<String, AnswerMethod> byName;
    private final Axis<AnswerMethod> axis;
    private final List<ExploitationMethod> exploitations;
    private final Axis<ExploitationMethod> exploitationAxis;

    private AnswerMethods(Builder b) {
        this.methods = List.copyOf(b.methods);
        this.byName = Map.copyOf(b.byName);
        this.axis = Axis.of(AXIS, AnswerMethod.class, LEARNER_BEST_NEIGHBORHOOD, false, this::named,
                AnswerMethod::name, (x, y) -> x.name().compareTo(y.name()))
                .describedAs("Methods compared: " + names());
        this.exploitations = List.copyOf(b.exploitations);
        this.exploitationAxis = Axis.of(EXPLOITATION_AXIS, ExploitationMethod.class, exploitations.get(0), false,
                this::exploitationNamed, ExploitationMethod::name,
                (x, y) -> Integer.compare(exploitations.indexOf(x), exploitations.indexOf(y)))
                .describedAs("Exploitation: " + either(exploitations.stream().map(e -> e.name() + " ("
                        + e.description() + ")").toList()));
    }

    /** {@return an empty registry's builder: the methods and exploitations of a registry of one's own} */
    public static Builder builder() {
        return new Builder();
    }

    /**
     * {@return the built-in methods, in this order: nearest-neighbour, damped-least-squares, learner-kN0,
     *     learner-kN-best (alias learner), jacobian, closed-loop; and the sweep's exploitations paper,
     *     jacobian, original}
     */
    public static AnswerMethods builtIn() {
        return BUILT_IN;
    }

    /** {@return a builder holding this registry's methods and exploitations, to register more} */
    public Builder toBuilder() {
        Builder b = new Builder();
        methods.forEach(b::register);
        exploitations.forEach(b::registerExploitation);
        return b;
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

    /** {@return the sweep's exploitations, in the order they were registered (the order of rows in files)} */
    public List<ExploitationMethod> exploitations() {
        return exploitations;
    }

    /**
     * {@return the exploitations' names, "a, b or c", in the order they were registered}
     *
     * @param which the exploitations to name
     */
    static String names(List<ExploitationMethod> which) {
        return either(which.stream().map(ExploitationMethod::name).toList());
    }

    private static String either(List<String> items) {
        int last = items.size() - 1;
        return last <= 0 ? String.join("", items) : String.join(", ", items.subList(0, last)) + " or " + items.get(last);
    }

    private ExploitationMethod exploitationNamed(String name) {
        String lower = name.toLowerCase(Locale.ROOT);
        for (ExploitationMethod e : exploitations) {
            if (e.name().equals(lower)) {
                return e;
            }
        }
        throw new IllegalArgumentException(EXPLOITATION_AXIS + " must be " + String.join(" or ",
                exploitations.stream().map(ExploitationMethod::name).toList()) + ", got '" + name + "'");
    }

    /**
     * {@return the sweep's exploitation axis of this registry, {@code --exploitation} and the plan key
     *     {@code exploitation}: it reads this registry's exploitations by name (in any case), writes one
     *     by its name, orders them as registered and defaults to the first registered (the paper's in the
     *     built-in registry); not in the seed; of the built-in registry it is {@link ArmAxes#EXPLOITATION}}
     */
    public Axis<ExploitationMethod> exploitationAxis() {
        return exploitationAxis;
    }

    /**
     * {@return the exploitation of a sweep's or a comparison's cell, whichever registry's axis it holds}
     *
     * @param cell a cell of a schema with an exploitation axis
     * @throws IllegalArgumentException if the cell's schema has no exploitation axis
     */
    public static ExploitationMethod exploitationOf(Cell cell) {
        return (ExploitationMethod) cell.values().get(cell.schema().indexOf(EXPLOITATION_AXIS));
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

    /**
     * Collects the methods and the exploitations of a registry, in order; a name is registered once
     * among the methods (with their aliases) and once among the exploitations.
     */
    public static final class Builder {

        private final List<AnswerMethod> methods = new ArrayList<>();
        private final Map<String, AnswerMethod> byName = new LinkedHashMap<>();
        private final List<ExploitationMethod> exploitations = new ArrayList<>();

        private Builder() {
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
                checkName("a method's", n);
                if (byName.containsKey(n) || names.indexOf(n) != names.lastIndexOf(n)) {
                    throw new IllegalArgumentException("method name '" + n + "' is registered already");
                }
            }
            methods.add(method);
            names.forEach(n -> byName.put(n, method));
            return this;
        }

        /**
         * Adds an exploitation of the sweep.
         *
         * @param exploitation the exploitation: its name made of lower-case letters, digits, '-' and '_',
         *     not registered yet among the exploitations
         * @return this builder
         * @throws IllegalArgumentException if the name is malformed or already registered, leaving the
         *     builder unchanged
         */
        public Builder registerExploitation(ExploitationMethod exploitation) {
            Objects.requireNonNull(exploitation, "exploitation");
            String n = exploitation.name();
            checkName("an exploitation's", n);
            if (!n.equals(n.toLowerCase(Locale.ROOT))) {
                throw new IllegalArgumentException("an exploitation's name must be lower case, got '" + n + "'");
            }
            if (exploitations.stream().anyMatch(e -> e.name().equals(n))) {
                throw new IllegalArgumentException("exploitation name '" + n + "' is registered already");
            }
            exploitations.add(exploitation);
            return this;
        }

        private static void checkName(String whose, String n) {
            if (n == null || !NAME.matcher(n).matches()) {
                throw new IllegalArgumentException(whose + " name must be letters, digits, '-' and '_', got '" + n
                        + "'");
            }
        }

        /**
         * {@return the registry of the methods and exploitations registered}
         *
         * @throws IllegalArgumentException if no exploitation is registered (the studies' exploitation axis
         *     needs a default)
         */
        public AnswerMethods build() {
            if (exploitations.isEmpty()) {
                throw new IllegalArgumentException("a registry needs at least one exploitation, the default of"
                        + " --exploitation");
            }
            return new AnswerMethods(this);
        }
    }
}
