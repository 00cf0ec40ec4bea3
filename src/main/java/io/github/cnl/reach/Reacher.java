package io.github.cnl.reach;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.tasks.arm.JointLimits;
import io.github.cnl.tasks.arm.LearnerInverseModel;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.function.UnaryOperator;

/**
 * Everything that reaches goals from data, put together: the {@link SampleStore} of observed
 * situations, the Jacobian provider, the open-loop {@link JacobianExploitation}, and the learners
 * that every situation is given to — the {@link ForwardModel} learnt by context agents (when the
 * Jacobian comes from its contexts) and, optionally, the paper's {@link InverseLearner}, so that the
 * paper's exploitation can be asked too. {@link #learn} feeds a situation to all of them;
 * {@link #closedLoop} runs the closed loop over the same parts, so that every execution is learnt by
 * all. Not thread-safe.
 */
public final class Reacher implements ObservationLearner {

    /** Where the Jacobian comes from. */
    public enum JacobianSource {
        /** The contexts of the forward model ({@link ContextJacobian}, centres pooled). */
        CONTEXTS,
        /** A local fit over the stored situations ({@link SampleJacobian}); no forward model is learnt. */
        SAMPLES,
        /**
         * The structure of a serial chain of revolute joints (each joint's axis line, {@link
         * ChainJacobian}): fitted once over the stored situations and answered anywhere with support
         * 0 where it explains all of them, else fitted around each posture, else the local affine
         * fit; 3 task coordinates; no forward model is learnt.
         */
        CHAIN
    }

    private final SampleStore store;
    private final ForwardModel forward;
    private final InverseLearner inverse;
    private final FitSettings fit;
    private final JointLimits limits;
    private final JacobianProvider jacobians;
    private final JacobianSource source;
    private final JacobianExploitation exploitation;

    private Reacher(Builder b) {
        this(new SampleStore(b.joints, b.dimension), b.source == JacobianSource.CONTEXTS
                ? new ForwardModel(b.joints, b.dimension, b.forward, b.options) : null,
                b.inverse == null ? null : new InverseLearner(b.joints, b.dimension, b.inverse, b.options),
                b.fit != null ? b.fit : b.source != JacobianSource.CONTEXTS ? FitSettings.SAMPLES_DEFAULT
                        : FitSettings.DEFAULT, b.reach, b.limits, b.source);
    }

    /**
     * A reacher of these parts, such as those read back from its file ({@link ReacherFile}).
     *
     * @param store the stored situations
     * @param forward the forward model (the Jacobians then come from its contexts), or null (they
     *     come from the samples)
     * @param inverse the paper's inverse learner, or null
     * @param fit how the local Jacobians are fitted
     * @param reach the reach settings
     * @param limits the joints' ranges, or null when the joints turn freely
     * @param source where the Jacobians come from: {@link JacobianSource#CONTEXTS} if and only if
     *     there is a forward model
     * @throws IllegalArgumentException if the parts differ in joints or task coordinates, or the
     *     source does not match the forward model, or a chain's structure is asked for with other
     *     than 3 task coordinates
     */
    Reacher(SampleStore store, ForwardModel forward, InverseLearner inverse, FitSettings fit, ReachSettings reach,
            JointLimits limits, JacobianSource source) {
        this.store = Objects.requireNonNull(store, "store");
        if (forward != null && (forward.joints() != store.joints() || forward.taskDimension() != store.taskDimension())) {
            throw new IllegalArgumentException("the forward model has " + forward.joints() + " joints and "
                    + forward.taskDimension() + " coordinates, the samples " + store.joints() + " and "
                    + store.taskDimension());
        }
        if (inverse != null && (inverse.joints() != store.joints() || inverse.taskDimension() != store.taskDimension())) {
            throw new IllegalArgumentException("the inverse learner has " + inverse.joints() + " joints and "
                    + inverse.taskDimension() + " coordinates, the samples " + store.joints() + " and "
                    + store.taskDimension());
        }
        this.source = Objects.requireNonNull(source, "source");
        if ((forward != null) != (source == JacobianSource.CONTEXTS)) {
            throw new IllegalArgumentException("Jacobians from " + source + (forward != null ? " with" : " without")
                    + " a forward model");
        }
        this.forward = forward;
        this.inverse = inverse;
        this.fit = Objects.requireNonNull(fit, "fit");
        this.limits = limits;
        this.jacobians = forward != null ? new ContextJacobian(forward, fit, ContextJacobian.Pooling.CENTRES)
                : source == JacobianSource.CHAIN ? new ChainJacobian(store, fit) : new SampleJacobian(store, fit);
        this.exploitation = new JacobianExploitation(store, jacobians, Objects.requireNonNull(reach, "reach"), limits);
    }

    /**
     * {@return a builder with the defaults: Jacobians from the contexts of a forward model with {@link
     * ForwardModel.Settings#defaults(long) its defaults} (seed 0), {@link FitSettings#DEFAULT} (with {@link
     * JacobianSource#SAMPLES}: {@link FitSettings#SAMPLES_DEFAULT}), {@link
     * ReachSettings}' defaults and no inverse learner}
     *
     * @param joints the number of joints n, &ge; 1 (&ge; 2 with an inverse learner)
     * @param taskDimension the number of task coordinates d, &ge; 1
     * @throws IllegalArgumentException if a count is below 1
     */
    public static Builder builder(int joints, int taskDimension) {
        return new Builder(joints, taskDimension);
    }

    /** Gives the situation to the store and to every learner (one learning cycle each). */
    @Override
    public void learn(double[] posture, double[] position) {
        Vectors.check(posture, store.joints(), "posture");
        Vectors.check(position, store.taskDimension(), "position");
        for (ObservationLearner l : all()) {
            l.learn(posture, position);
        }
    }

    /**
     * Chooses how the nearest situations and contexts are searched; the answers are the same
     * either way (for the benchmarks that compare the two).
     *
     * @param useIndex true (the default) for the indexes, false for plain linear scans
     */
    void useIndex(boolean useIndex) {
        store.useIndex(useIndex);
        if (forward != null) {
            forward.mirror().useColumns(useIndex);
        }
    }

    /** @return the stored situations */
    SampleStore store() {
        return store;
    }

    /** {@return the number of joints n} */
    public int joints() {
        return store.joints();
    }

    /** {@return the number of task coordinates d} */
    public int taskDimension() {
        return store.taskDimension();
    }

    /** {@return the number of situations learnt: the training data, then every execution of its closed loops} */
    public int situations() {
        return store.size();
    }

    /** {@return where the Jacobian comes from} */
    public JacobianSource jacobianSource() {
        return source;
    }

    /** {@return how the local Jacobians are fitted} */
    public FitSettings fitSettings() {
        return fit;
    }

    /** {@return the reach settings of its open loop and of {@link #closedLoop(World, ReachableSet)}} */
    public ReachSettings reachSettings() {
        return exploitation.settings();
    }

    /** {@return the joints' ranges every proposed posture lies within, if it has limits} */
    public Optional<JointLimits> limits() {
        return Optional.ofNullable(limits);
    }

    /** {@return the forward model, if the Jacobian comes from its contexts} */
    public Optional<ForwardModel> forwardModel() {
        return Optional.ofNullable(forward);
    }

    /** {@return the paper's inverse learner, if one was asked for} */
    public Optional<InverseLearner> inverseLearner() {
        return Optional.ofNullable(inverse);
    }

    /** {@return the Jacobian provider} */
    public JacobianProvider jacobians() {
        return jacobians;
    }

    /** {@return the open-loop exploitation (it learns nothing)} */
    public JacobianExploitation openLoop() {
        return exploitation;
    }

    /**
     * {@return a closed loop over these parts: every execution is stored and learnt by the forward model and
     * the inverse learner}
     *
     * @param world where executed postures land
     * @param reachable the reachable set (what a goal outside it is replaced by)
     */
    public ClosedLoop closedLoop(World world, ReachableSet reachable) {
        return new ClosedLoop(exploitation, world, reachable, learners());
    }

    /**
     * {@return a closed loop over these parts with other reach settings (such as more attempts):
     * every execution is stored and learnt by the forward model and the inverse learner, as by
     * {@link #closedLoop(World, ReachableSet)}; the reacher's own settings are unchanged}
     *
     * @param world where executed postures land
     * @param reachable the reachable set (what a goal outside it is replaced by)
     * @param settings the loop's damping, starts, error scale, attempts and tolerance
     */
    public ClosedLoop closedLoop(World world, ReachableSet reachable, ReachSettings settings) {
        Objects.requireNonNull(settings, "settings");
        return new ClosedLoop(new JacobianExploitation(store, jacobians, settings, limits), world, reachable,
                learners());
    }

    private List<ObservationLearner> learners() {
        List<ObservationLearner> learners = new ArrayList<>();
        if (forward != null) {
            learners.add(forward);
        }
        if (inverse != null) {
            learners.add(inverse);
        }
        return learners;
    }

    private List<ObservationLearner> all() {
        List<ObservationLearner> all = new ArrayList<>(3);
        all.add(store);
        if (forward != null) {
            all.add(forward);
        }
        if (inverse != null) {
            all.add(inverse);
        }
        return all;
    }

    /**
     * Builds a {@link Reacher}; each setter checks its argument and names it in its exception.
     */
    public static final class Builder {
        private final int joints;
        private final int dimension;
        private JacobianSource source = JacobianSource.CONTEXTS;
        private ForwardModel.Settings forward = ForwardModel.Settings.defaults(0);
        private LearnerInverseModel.Parameters inverse;
        private FitSettings fit;
        private ReachSettings reach = ReachSettings.builder().build();
        private UnaryOperator<LearnerConfig> options = UnaryOperator.identity();
        private JointLimits limits;

        private Builder(int joints, int dimension) {
            if (joints < 1) {
                throw new IllegalArgumentException("joints must be >= 1, got " + joints);
            }
            if (dimension < 1) {
                throw new IllegalArgumentException("taskDimension must be >= 1, got " + dimension);
            }
            this.joints = joints;
            this.dimension = dimension;
        }

        /**
         * {@return this builder}
         *
         * @param from where the Jacobian comes from
         * @throws IllegalArgumentException if it is {@link JacobianSource#CHAIN} and the task does not
         *     have 3 coordinates
         */
        public Builder jacobians(JacobianSource from) {
            Objects.requireNonNull(from, "from");
            if (from == JacobianSource.CHAIN && dimension != 3) {
                throw new IllegalArgumentException("from: a chain's structure needs 3 task coordinates, the reacher has "
                        + dimension);
            }
            this.source = from;
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param settings the forward model's learner's parameters (used with
         *     {@link JacobianSource#CONTEXTS})
         */
        public Builder forwardModel(ForwardModel.Settings settings) {
            this.forward = Objects.requireNonNull(settings, "settings");
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param parameters the paper's inverse learner's parameters; it then learns every situation too
         * @throws IllegalArgumentException if the arm has fewer than 2 joints
         */
        public Builder inverseLearner(LearnerInverseModel.Parameters parameters) {
            Objects.requireNonNull(parameters, "parameters");
            if (joints < 2) {
                throw new IllegalArgumentException("an inverse learner needs >= 2 joints, got " + joints);
            }
            this.inverse = parameters;
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param learnerOptions sets the options of the forward model's and the inverse learner's
         *     learners beyond their parameters (the update's weighting, the neighbourhood cap) on the
         *     configuration those give; it must keep each learner's perceptions and outputs (checked
         *     when the reacher is built). The default changes nothing.
         */
        public Builder learnerOptions(UnaryOperator<LearnerConfig> learnerOptions) {
            this.options = Objects.requireNonNull(learnerOptions, "learnerOptions");
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param settings how the local Jacobians are fitted (default: {@link FitSettings#DEFAULT} over the
         *     contexts, {@link FitSettings#SAMPLES_DEFAULT} over the stored situations)
         */
        public Builder fit(FitSettings settings) {
            this.fit = Objects.requireNonNull(settings, "settings");
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param settings damping, starts, error scale, attempts and tolerance
         */
        public Builder reach(ReachSettings settings) {
            this.reach = Objects.requireNonNull(settings, "settings");
            return this;
        }

        /**
         * Keeps every posture within joint limits.
         *
         * @param ranges the joints' ranges: every posture the open and the closed loop propose then lies
         *     within them, each damped step solved by an active set (a joint that would leave its range
         *     is fixed at the bound, the others solved again). Without (the default) the joints turn
         *     freely.
         * @return this builder
         * @throws IllegalArgumentException if the ranges are not of the reacher's n joints
         */
        public Builder limits(JointLimits ranges) {
            Objects.requireNonNull(ranges, "ranges");
            if (ranges.joints() != joints) {
                throw new IllegalArgumentException("limits must hold " + joints + " joints, got " + ranges.joints());
            }
            this.limits = ranges;
            return this;
        }

        /** {@return the reacher, which has learnt nothing yet} */
        public Reacher build() {
            return new Reacher(this);
        }
    }
}
