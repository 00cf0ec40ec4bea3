/**
 * An agent kernel in the style of AMAK: {@link io.github.cnl.amas.Agent}s with lifecycle hooks
 * ({@code onPerceive}, {@code onDecide}, {@code onAct}, {@code computeCriticality}), driven in
 * cycles by an {@link io.github.cnl.amas.Amas} that applies creations and destructions only at
 * cycle boundaries, in a shared {@link io.github.cnl.amas.Environment}. Configuration is injected
 * through constructors, agent ids are counted per system and nothing is static and mutable.
 *
 * <p><b>Not part of the stable API</b>: public only because the learner ({@code io.github.cnl.core})
 * builds on it; {@link io.github.cnl.core.ContextLearner} holds its AMAS privately, so a user of cnl
 * never needs this package, which may change in any release (README, "Stable API").
 */
package io.github.cnl.amas;
