// esbuild bundles the stylesheet imported by main.ts into viewer.css.
declare module "*.css";
