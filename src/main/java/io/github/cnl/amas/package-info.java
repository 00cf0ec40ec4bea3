/**
 * An agent kernel in the style of AMAK: {@link io.github.cnl.amas.Agent}s with lifecycle hooks
 * ({@code onPerceive}, {@code onDecide}, {@code onAct}, {@code computeCriticality}), driven in
 * cycles by an {@link io.github.cnl.amas.Amas} that applies creations and destructions only at
 * cycle boundaries, in a shared {@link io.github.cnl.amas.Environment}. Configuration is injected
 * through constructors, agent ids are counted per system and nothing is static and mutable.
 */
package io.github.cnl.amas;
